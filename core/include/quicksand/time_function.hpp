#pragma once
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace quicksand {

/// A prescribed value as a function of simulated time: constant, a linear ramp, a step, or a
/// piecewise-linear table (constant before its first and after its last point). Units are
/// those of the quantity it prescribes; time in s.
class TimeFunction {
 public:
  /// A constant `value`.
  static TimeFunction constant(double value);
  /// `initial` until `start`, then rising at `rate` per second.
  static TimeFunction ramp(double initial, double rate, double start = 0);
  /// Through the (time, value) points, in increasing time.
  static TimeFunction table(std::vector<std::pair<double, double>> points);
  /// A Heaviside step: `before` for times before `at` (s), `after` from `at` on (at `at` itself
  /// the value is `after`).
  static TimeFunction step(double before, double after, double at);
  /// Reads {"type": "constant", "value": v} | {"type": "ramp", "initial", "rate", "start"} |
  /// {"type": "step", "before", "after", "at"} | {"type": "table", "points": [[t, v], ...]} (shape validated by the schema that declares
  /// it); throws ParameterError at `pointer` for a missing key or times out of order.
  static TimeFunction from_json(const nlohmann::json& j, const std::string& pointer);

  double operator()(double time) const;

 private:
  std::vector<std::pair<double, double>> points_;  // piecewise linear
  double rate_after_ = 0;                          // slope after the last point (a ramp)
};

}  // namespace quicksand
