#pragma once
#include "quicksand/family.hpp"
#include "quicksand/interfaces/pluggable.hpp"
#include "quicksand/interfaces/run_context.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// Writes snapshots of the state (VTK, CSV, ...) at a fixed interval of simulated time.
class Writer : public Pluggable {
 public:
  static constexpr Family family = Family::writer;
  /// Prepares the writer's files; called once before the first step.
  virtual void initialize(const SimulationState& state, const RunContext& run) = 0;
  /// Refuses, before the run starts, a case this writer cannot serve (ParameterError, pointer
  /// relative to its object). Called after the particles, plates and fluid grid exist.
  virtual void check(const SimulationState&) const {}
  /// Writes one snapshot of `state`.
  virtual void write(const SimulationState& state) = 0;
  /// Completes the files (collections, indices) with the final `state`; called at the end of a
  /// run and after a failed one.
  virtual void finalize(const SimulationState& state) = 0;
};

}  // namespace quicksand
