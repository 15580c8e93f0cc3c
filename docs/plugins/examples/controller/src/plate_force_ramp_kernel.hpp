#pragma once
#include <algorithm>
#include <array>

namespace example_controller {

/// The ramped force at time `t` [s], N: F(t) = final min(max(t, 0) / ramp_time, 1), with
/// `final` the held force [N] and `ramp_time` > 0 [s]. A stateless function of its arguments.
inline std::array<double, 3> ramp_force(const std::array<double, 3>& final, double ramp_time,
                                        double t) {
  const double s = std::clamp(t / ramp_time, 0.0, 1.0);
  return {s * final[0], s * final[1], s * final[2]};
}

}  // namespace example_controller
