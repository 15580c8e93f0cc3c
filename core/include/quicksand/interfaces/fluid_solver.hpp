#pragma once
#include <limits>

#include "quicksand/family.hpp"
#include "quicksand/interfaces/pluggable.hpp"
#include "quicksand/interfaces/run_context.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// A pore-fluid solver with a preCICE-like lifecycle. Particle <-> grid transfer is not its job:
/// that belongs to the ParticleGridCoupling.
class FluidSolver : public Pluggable {
 public:
  static constexpr Family family = Family::fluid_solver;
  /// True when the solver has a fluid (the `none` solver has not).
  virtual bool has_fluid() const = 0;
  /// Allocates the grid and sets the initial fields, after the particles are inserted.
  virtual void initialize(const SimulationState& state, const RunContext& run) = 0;
  /// Advances the fluid fields by `dt` seconds.
  virtual void advance(const SimulationState& state, double dt) = 0;
  /// Largest stable or accurate fluid step, s (infinity when unlimited).
  virtual double max_time_step() const { return std::numeric_limits<double>::infinity(); }
  /// Releases resources at the end of a run.
  virtual void finalize() {}
};

}  // namespace quicksand
