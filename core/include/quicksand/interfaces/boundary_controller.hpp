#pragma once
#include "quicksand/family.hpp"
#include "quicksand/interfaces/pluggable.hpp"
#include "quicksand/interfaces/run_context.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// Drives a boundary each DEM substep (servo normal stress, imposed shear, base pressure).
class BoundaryController : public Pluggable {
 public:
  static constexpr Family family = Family::boundary_controller;
  /// Refuses, before the run starts, a case it cannot drive (ParameterError, pointer relative
  /// to its object): an unknown plate, no fluid. The plates and the fluid grid exist.
  virtual void check(const SimulationState&) const {}
  /// Whether it sets the fluid's base pressure (FluidGrid::base_pressure) itself, so that a
  /// solver that solves for that pressure (base "inflow") refuses the case in its check().
  virtual bool drives_base_pressure() const { return false; }
  /// Called once after the particles are inserted.
  virtual void initialize(SimulationState& state, const RunContext& run) = 0;
  /// Updates boundary loads or velocities for the substep that starts at `state.step.time`.
  virtual void apply(SimulationState& state) = 0;
};

}  // namespace quicksand
