#pragma once
#include "quicksand/family.hpp"
#include "quicksand/interfaces/pluggable.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// Puts particles into the state before the first step (lattices, random packings, readers).
class ParticleSource : public Pluggable {
 public:
  static constexpr Family family = Family::particle_source;
  /// Appends this source's particles to `state.particles` (materials are already loaded).
  virtual void insert(SimulationState& state) = 0;
  /// How many particles insert() will add, known from the parameters alone (before any is
  /// made), so that the loop can refuse a case beyond the machine's memory at once; negative
  /// when unknown without reading a file (the default). A double: a bad case may ask for more
  /// than any integer type holds.
  virtual double count() const { return -1; }
};

}  // namespace quicksand
