#pragma once
#include "quicksand/interfaces/fluid_solver.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::none {

/// No pore fluid: a dry run. The loop skips the fluid phases when has_fluid() is false.
class NoFluid final : public FluidSolver {
 public:
  explicit NoFluid(Parameters&) {}
  bool has_fluid() const override { return false; }
  void initialize(SimulationState&, const RunContext&, const DragLaw&) override {}
  void advance(SimulationState&, double) override {}
};

}  // namespace quicksand::none
