#pragma once
#include <chrono>
#include <cstddef>
#include <string>

#include "quicksand/state/simulation_state.hpp"

namespace quicksand::cli {

/// Shows a run's progress: a bar with rate and ETA on a terminal, periodic log lines otherwise.
class Progress {
 public:
  /// `mode` is auto | bar | log | none; `log_every` is the wall-clock interval of log lines, s.
  Progress(const std::string& mode, double log_every, std::size_t particles);
  /// Reports the state after a fluid step of a run of `duration` s.
  void operator()(const StepInfo& step, double duration);
  /// Ends the bar's line.
  void done();

 private:
  using Clock = std::chrono::steady_clock;
  std::string line(const StepInfo& step, double duration, double elapsed) const;
  bool bar_;
  bool log_;
  double log_every_;
  std::size_t particles_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = start_;
};

}  // namespace quicksand::cli
