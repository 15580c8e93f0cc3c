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
};

}  // namespace quicksand
