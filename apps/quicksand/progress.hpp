#pragma once
#include <chrono>
#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "quicksand/state/simulation_state.hpp"

namespace quicksand::cli {

/// The simulated time a run has left and what bounds it.
struct TimeLeft {
  double seconds = 0;  ///< s of simulated time
  std::string bound;   ///< "duration", "slip at the current speed", "base pressure at the current rate"
  bool may_end_sooner = false;  ///< another stop criterion than the bounding one could end it sooner
};

/// Estimates the simulated time left to the end of a run of `duration` s with the stop criteria
/// `stop` (the resolved /run/stop): the duration, or sooner when a plate's slip (at its current
/// x speed) or the base pressure (at `pressure_rate`, Pa/s, as last observed) reaches its stop
/// value first.
TimeLeft simulated_time_left(const SimulationState& state, double duration, const nlohmann::json& stop,
                             std::optional<double> pressure_rate);

/// Shows a run's progress: a bar with rate and ETA on a terminal, periodic log lines otherwise.
class Progress {
 public:
  /// `mode` is auto | bar | log | none; `log_every` is the wall-clock interval of log lines, s;
  /// `stop` the resolved /run/stop, which the ETA takes into account.
  Progress(const std::string& mode, double log_every, std::size_t particles, nlohmann::json stop);
  /// Reports the state after a fluid step of a run of `duration` s.
  void operator()(const SimulationState& state, double duration);
  /// Erases the bar's line (before another line is printed); the next report redraws it.
  void clear();
  /// Ends the bar's line.
  void done();

 private:
  using Clock = std::chrono::steady_clock;
  std::string line(const SimulationState& state, double duration, double elapsed);
  void observe_pressure(const SimulationState& state);
  bool bar_;
  bool log_;
  double log_every_;
  std::size_t particles_;
  nlohmann::json stop_;
  Clock::time_point start_ = Clock::now();
  Clock::time_point last_ = start_;
  double start_time_ = -1;  ///< simulated time of the first report, s
  std::optional<double> pressure_rate_;  ///< Pa/s over the last observation interval
  double observed_time_ = -1, observed_pressure_ = 0;
  bool bar_drawn_ = false;
};

}  // namespace quicksand::cli
