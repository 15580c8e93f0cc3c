#pragma once
#include <array>
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quicksand/interfaces/run_events.hpp"
#include "quicksand/io/output_files.hpp"
#include "quicksand/loop/case_models.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// The snapshot triggers of a run (docs/snapshot_triggers.md): the writers and probes whose
/// "failure_snapshots" ask for a pre-failure, a during-failure and a post-failure snapshot
/// around the first failure window that a probe (probe.shear) publishes as FailureNews.
///
/// - pre_failure: the state at or just before the window's start minus `lead`. The window is
///   known only once the drop has reached the threshold, so the loop keeps copies of the state
///   at the source probe's samples from (candidate maximum - lead) on, at most `buffer` of them,
///   and writes the chosen copy when the window opens.
/// - during_failure: the state of the sample that opened the window (its drop first reached the
///   threshold; it lies between the maximum and the minimum).
/// - post_failure: the first DEM step at or after the window's end plus `lag` (the window
///   closes when mu_app rises again, so the end is known by then unless lag is shorter than the
///   sampling interval: then it is written when the window closes).
class SnapshotTriggers {
 public:
  static constexpr std::array<const char*, 3> labels = {"pre_failure", "during_failure", "post_failure"};

  /// Collects the triggers of `models`; refuses (ParameterError, pointer from the case's root)
  /// a trigger on a probe without snapshot outputs, a probe index that publishes no failure
  /// windows, triggers naming different probes, or triggers with no publishing probe at all.
  void setup(const CaseModels& models);
  /// Whether any model asked for failure snapshots.
  bool active() const { return !triggers_.empty(); }
  /// Whether probe `probe` is the source of the failure news.
  bool is_source(std::size_t probe) const { return active() && source_ == probe; }
  /// Whether writer `writer` also writes on its own schedule.
  bool regular(std::size_t writer) const;
  /// Takes news (from any probe; only the source's counts) at simulated time `now` (s). News
  /// published on a restart marks the snapshots the run before the checkpoint wrote as done.
  void observe(const FailureNews& news, double now);
  /// Keeps a copy of `state` for the pre-failure snapshot (the source probe sampled it).
  void keep(const SimulationState& state);
  /// Writes the snapshots due at `state` through their models, and failure_snapshots.json;
  /// returns whether it wrote any.
  bool write_due(const SimulationState& state, CaseModels& models, io::OutputFiles& files);

 private:
  struct Trigger {
    bool writer;        // else a probe
    std::size_t index;  // in /writers or /probes
    std::string pointer, type;
    FailureSnapshots spec;
    std::array<bool, 3> done{};
  };
  /// A kept state with its own copies of the contact lists it points to.
  struct Kept {
    SimulationState state;
    dem::PairList pairs;
    dem::WallPairList wall_pairs;
  };
  const SimulationState& pre_failure_state(double target, const SimulationState& now) const;
  void drop_oldest();  // the oldest kept state goes (to spare_, for its memory)
  void write(Trigger& t, std::size_t label, const SimulationState& state, double target, CaseModels& models);

  std::vector<Trigger> triggers_;
  std::size_t source_ = 0;
  double most_lead_ = 0;
  std::size_t most_kept_ = 0;
  std::optional<FailureNews> news_;  // the source's latest
  std::deque<Kept> kept_;
  std::vector<Kept> spare_;  // a dropped state whose memory keep() reuses
  bool warned_ = false;
  nlohmann::json record_ = nlohmann::json::array();
};

}  // namespace quicksand
