#pragma once
#include "quicksand/interfaces/particle_grid_coupling.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::none {

/// No particle-grid coupling: nothing is deposited and no fluid force is applied.
class NoCoupling final : public ParticleGridCoupling {
 public:
  explicit NoCoupling(Parameters&) {}
  void particles_to_grid(const SimulationState&, FluidSolver&) override {}
  void add_fluid_forces(SimulationState&, const FluidSolver&, const DragLaw&) override {}
};

}  // namespace quicksand::none
