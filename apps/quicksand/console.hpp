#pragma once
#include <chrono>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "quicksand/state/simulation_state.hpp"

namespace quicksand::cli {

/// One column of the console line: its header (name and unit) and its value read off the state.
struct ConsoleColumn {
  std::string header;
  std::function<double(const SimulationState&)> value;
  bool integer = false;  ///< printed without a fraction (steps, contacts)
};

/// The columns /run/output/console/columns names, in that order. Stress, speed and slip columns
/// read the plate named `plate` (its index in state.plates); ConfigError at
/// /run/output/console/columns/K when a column needs a plate the case lacks. Wall-clock columns
/// are measured from `start`.
std::vector<ConsoleColumn> console_columns(const nlohmann::json& names, const SimulationState& state,
                                           const std::string& plate,
                                           std::chrono::steady_clock::time_point start);

/// A thermo-style console line (like LAMMPS' thermo_style) every /run/output/console/every s of
/// simulated time, through the log (the console and run.log): a header line, then one line per
/// interval and one at the end. Off when `every` is 0.
class Console {
 public:
  /// `config` is the resolved /run/output/console.
  Console(const nlohmann::json& config, const SimulationState& state);
  /// Whether a line is due: the first at the start, then at the first step at or past each
  /// multiple of the interval after it.
  bool due(const SimulationState& state) const;
  /// Prints the state's line (and the header before the first).
  void print(const SimulationState& state);
  /// Prints the last state's line unless it was just printed.
  void done(const SimulationState& state);

 private:
  double every_ = 0;
  std::vector<ConsoleColumn> columns_;
  std::optional<double> first_time_;  ///< s, of the first line
  std::uint64_t intervals_ = 0;       ///< intervals after the first line whose line is printed
  std::uint64_t last_step_ = 0;
  bool header_printed_ = false;
};

}  // namespace quicksand::cli
