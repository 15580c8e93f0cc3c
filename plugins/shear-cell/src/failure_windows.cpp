#include "failure_windows.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace quicksand::shear {

namespace {
// The window from the maximum at `peak` to the sample `end` (inclusive), detected at `detected`.
FailureWindow window(const std::vector<ShearSample>& s, std::size_t peak, std::size_t end, std::size_t detected,
                     bool closed) {
  FailureWindow w{s[peak].time, s[peak].friction, s[peak].pressure, s[end].time, s[end].friction, s[end].pressure,
                  s[detected].time, s[peak].friction - s[end].friction, 0.0,
                  std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), closed};
  for (std::size_t k = peak; k <= end; ++k) {
    w.peak_slip_speed = std::max(w.peak_slip_speed, std::abs(s[k].slip_speed));
    w.porosity_min = std::min(w.porosity_min, s[k].porosity);
    w.porosity_max = std::max(w.porosity_max, s[k].porosity);
  }
  return w;
}
}  // namespace

FailureScan scan_failure_windows(const std::vector<ShearSample>& series, double threshold) {
  FailureScan scan;
  constexpr std::size_t none = static_cast<std::size_t>(-1);
  std::size_t peak = none, detected = none;  // the candidate maximum; the sample that opened a window
  double last = -std::numeric_limits<double>::infinity();
  bool falling = false;  // since the last local maximum
  for (std::size_t k = 0; k < series.size(); ++k) {
    const double mu = series[k].friction;
    if (mu > last && falling) {  // sample k - 1 was a local minimum
      if (detected != none) scan.closed.push_back(window(series, peak, k - 1, detected, true));
      peak = detected = none;
      falling = false;
    }
    if (mu < last) falling = true;
    last = mu;
    if (peak == none || mu > series[peak].friction) {
      peak = k;
    } else if (detected == none && series[peak].friction - mu >= threshold) {
      detected = k;
    }
  }
  if (detected != none) scan.open = window(series, peak, series.size() - 1, detected, false);
  scan.keep_from = peak == none ? 0 : peak;
  return scan;
}

}  // namespace quicksand::shear
