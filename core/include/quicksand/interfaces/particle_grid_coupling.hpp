#pragma once
#include "quicksand/family.hpp"
#include "quicksand/interfaces/drag_law.hpp"
#include "quicksand/interfaces/pluggable.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// Transfers between particles and the fluid grid state.fluid. Only free particles whose centre
/// lies in the fluid domain take part (plates lie outside it, docs/conventions.md).
class ParticleGridCoupling : public Pluggable {
 public:
  static constexpr Family family = Family::particle_grid_coupling;
  /// Deposits the particles' solid volume (m^3), volume-weighted velocity (m/s) and diameter
  /// (m) onto the cells; the deposited volume equals the particles' volume. When the solver
  /// carries a fluid velocity, also each particle's drag coefficient f_i from `drag` (kept in
  /// ParticleArrays::drag_coefficient, kg/s) and its sums over the cells, sum w f and
  /// sum w f v, which the solver treats implicitly.
  virtual void particles_to_grid(SimulationState& state, const DragLaw& drag) = 0;
  /// Sets every particle's fluid force (ParticleArrays::fluid_f*, N) from the grid's fields,
  /// buoyancy included (with a fluid velocity, the drag f_i (u_f - v_i) uses the coefficients of
  /// the last deposit, so that the fluid loses exactly what the particles gain), and the fluid
  /// force on the plates (an undrained top plate feels p_top A upward).
  virtual void compute_fluid_forces(SimulationState& state) = 0;
};

}  // namespace quicksand
