#pragma once
#include "quicksand/family.hpp"
#include "quicksand/interfaces/drag_law.hpp"
#include "quicksand/interfaces/fluid_solver.hpp"
#include "quicksand/interfaces/pluggable.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// Transfers between particles and the fluid grid: solid volume and momentum sources to the grid
/// once per fluid step, fluid forces to the particles every DEM substep.
class ParticleGridCoupling : public Pluggable {
 public:
  static constexpr Family family = Family::particle_grid_coupling;
  /// Deposits solid volume fraction and interphase momentum of `state` onto `fluid`'s grid.
  virtual void particles_to_grid(const SimulationState& state, FluidSolver& fluid) = 0;
  /// Adds the fluid force (drag from `drag`, pressure gradient, buoyancy) to each particle, N.
  virtual void add_fluid_forces(SimulationState& state, const FluidSolver& fluid,
                                const DragLaw& drag) = 0;
};

}  // namespace quicksand
