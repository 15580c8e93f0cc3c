#pragma once
#include "quicksand/family.hpp"
#include "quicksand/interfaces/drag_law.hpp"
#include "quicksand/interfaces/pluggable.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// Transfers between particles and the fluid grid state.fluid. Only free particles whose centre
/// lies in the fluid domain take part (plates lie outside it, conventions.md).
class ParticleGridCoupling : public Pluggable {
 public:
  static constexpr Family family = Family::particle_grid_coupling;
  /// Deposits the particles' solid volume (m^3), volume-weighted velocity (m/s) and diameter
  /// (m) onto the cells; the deposited volume equals the particles' volume.
  virtual void particles_to_grid(SimulationState& state) = 0;
  /// Sets every particle's fluid force (ParticleArrays::fluid_f*, N) from the grid's fields
  /// and `drag`, buoyancy included, and the fluid force on the plates (an undrained top plate
  /// feels p_top A upward).
  virtual void compute_fluid_forces(SimulationState& state, const DragLaw& drag) = 0;
};

}  // namespace quicksand
