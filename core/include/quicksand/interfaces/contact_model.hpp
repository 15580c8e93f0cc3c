#pragma once
#include <cstddef>

#include "quicksand/family.hpp"
#include "quicksand/interfaces/pluggable.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// A contact law: adds contact forces and torques to the particles each DEM substep.
class ContactModel : public Pluggable {
 public:
  static constexpr Family family = Family::contact_model;
  /// Number of doubles of history the model keeps per contact (0 for history-free laws).
  virtual std::size_t history_size() const = 0;
  /// Largest distance between surfaces at which the model exerts a force, m (0: touching only).
  virtual double interaction_range() const = 0;
  /// Adds the contact forces of the current configuration to `state.particles` (fx.., tx..).
  virtual void add_forces(SimulationState& state) = 0;
};

}  // namespace quicksand
