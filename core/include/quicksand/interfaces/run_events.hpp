#pragma once
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace quicksand {

/// The times of a failure window (probe.shear's failure.json), s.
struct FailureWindowTimes {
  double start = 0;     ///< the local maximum of mu_app (onset)
  double detected = 0;  ///< the first sample whose drop reached the threshold
  double end = 0;       ///< the next local minimum (closed), else the last sample so far
  bool closed = false;  ///< mu_app has risen again after the minimum
};

/// What a probe that watches for failure windows says after a sample: the snapshot triggers
/// (writers' and probes' "failure_snapshots") read it.
struct FailureNews {
  double time = 0;            ///< the sample's time, s
  double candidate_time = 0;  ///< the current local-maximum candidate (a window would start there), s
  /// The run's first failure window, once one has opened.
  std::optional<FailureWindowTimes> first;
  bool restored = false;  ///< published on a restart: the state the checkpoint left, not a new sample
  std::size_t source = 0; ///< index of the publishing probe in /probes (set by the loop)
};

/// The events models publish during a run, collected by the loop after each model's turn.
/// Owned by the loop; a model receives it in RunContext::events.
class RunEvents {
 public:
  /// Publishes failure news (probes that watch for failure windows).
  void publish(const FailureNews& news) { failure_.push_back(news); }
  /// The failure news published since the last call, oldest first.
  std::vector<FailureNews> take_failure_news() { return std::exchange(failure_, {}); }

 private:
  std::vector<FailureNews> failure_;
};

}  // namespace quicksand
