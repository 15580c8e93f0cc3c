#pragma once
#include "quicksand/interfaces/particle_grid_coupling.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::none {

/// No particle-grid exchange.
class NoCoupling final : public ParticleGridCoupling {
 public:
  explicit NoCoupling(Parameters&) {}
  void particles_to_grid(SimulationState&, const DragLaw&) override {}
  void compute_fluid_forces(SimulationState&) override {}
};

}  // namespace quicksand::none
