#pragma once
#include <limits>

#include "quicksand/family.hpp"
#include "quicksand/interfaces/drag_law.hpp"
#include "quicksand/interfaces/pluggable.hpp"
#include "quicksand/interfaces/run_context.hpp"
#include "quicksand/io/binary_stream.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// A pore-fluid solver with a preCICE-like lifecycle, acting on the grid in
/// SimulationState::fluid (made by the loop from /grid). Particle <-> grid transfer is not its
/// job: that belongs to the ParticleGridCoupling, which has deposited the solid fields before
/// each advance().
class FluidSolver : public Pluggable {
 public:
  static constexpr Family family = Family::fluid_solver;
  /// True when the solver has a fluid (the `none` solver has not).
  virtual bool has_fluid() const = 0;
  /// Sets the fluid's properties, boundary conditions and initial fields on state.fluid
  /// (allocated, with the initial solid deposited), after the particles are inserted. On a
  /// restart (run.restarted) the fields come from the checkpoint and must be kept. `drag` is the case's drag law
  /// (it outlives the solver), for a solver that takes its permeability from it.
  virtual void initialize(SimulationState& state, const RunContext& run, const DragLaw& drag) = 0;
  /// Refuses, before the run starts, settings that cannot work with this case and drag law:
  /// throws ParameterError with a pointer relative to the solver's object. The grid exists.
  virtual void check(const SimulationState&, const DragLaw&) const {}
  /// Advances the fluid fields of state.fluid from state.step.time by `dt` seconds.
  virtual void advance(SimulationState& state, double dt) = 0;
  /// The fluid step the solver proposes next (its accuracy control), s; infinity when it has
  /// no preference. The loop keeps it within /run/fluid's limits.
  virtual double next_time_step() const { return std::numeric_limits<double>::infinity(); }
  /// Writes the solver's own state (beyond the grid fields) for a checkpoint.
  virtual void save(io::BinaryWriter&) const {}
  /// Reads what save() wrote.
  virtual void restore(io::BinaryReader&) {}
  /// Releases resources at the end of a run.
  virtual void finalize() {}
};

}  // namespace quicksand
