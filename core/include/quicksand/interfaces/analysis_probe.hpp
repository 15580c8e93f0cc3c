#pragma once
#include <string>

#include "quicksand/family.hpp"
#include "quicksand/io/binary_stream.hpp"
#include "quicksand/interfaces/pluggable.hpp"
#include "quicksand/interfaces/run_context.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// Measures the state at a fixed interval of simulated time (the case's `every`, s) and writes
/// what it measured into the output folder.
class AnalysisProbe : public Pluggable {
 public:
  static constexpr Family family = Family::analysis_probe;
  /// Refuses, before the run starts and before anything is written, a case this probe cannot
  /// measure (ParameterError, pointer relative to its object): an unknown plate, no fluid.
  /// Called after the particles, plates and fluid grid exist; `validate` calls it too.
  virtual void check(const SimulationState&) const {}
  /// Opens the probe's outputs; called once before the first step.
  virtual void initialize(const SimulationState& state, const RunContext& run) = 0;
  /// Takes one sample of `state`.
  virtual void sample(const SimulationState& state) = 0;
  /// Flushes and closes the outputs; called at the end of a run and after a failed one.
  virtual void finalize() = 0;
  /// Writes the probe's running state (references, detectors; not its outputs) for a checkpoint.
  virtual void save(io::BinaryWriter&) const {}
  /// Reads what save() wrote, after initialize() on a restart: the probe goes on as if never stopped.
  virtual void restore(io::BinaryReader&) {}
  /// Whether the probe publishes FailureNews (RunContext::events): snapshot triggers may name it.
  virtual bool publishes_failure_windows() const { return false; }
  /// Whether the probe has snapshot outputs (histograms, maps) that snapshot() writes: only such
  /// a probe may take "failure_snapshots".
  virtual bool has_snapshots() const { return false; }
  /// Writes the snapshot outputs only (no series row, no running state changed) for `state`,
  /// labelled "pre_failure", "during_failure" or "post_failure"; `state` may be an earlier one
  /// kept by the loop (its step.time says when).
  virtual void snapshot(const SimulationState&, const std::string& /*label*/) {}
};

}  // namespace quicksand
