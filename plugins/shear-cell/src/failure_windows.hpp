#pragma once
#include <cstddef>
#include <optional>
#include <vector>

namespace quicksand::shear {

/// One sample of a shear run, as the failure-window scan reads it.
struct ShearSample {
  double time;       ///< s
  double friction;   ///< mu_app (1)
  double pressure;   ///< the p of mu_app, Pa (excess over hydrostatic)
  double slip_speed; ///< |v_x| of the sheared plate, m/s (>= 0)
  double porosity;   ///< bulk porosity of the layer (1)
};

/// A failure window (the reference paper's "failure interval", after Dorostkar et al. 2017):
/// from a local maximum of mu_app to the next local minimum, when the drop between them is at
/// least the threshold. Times in s, pressures in Pa.
struct FailureWindow {
  double start_time, start_friction, start_pressure;  ///< at the local maximum (onset; p_f)
  double end_time, end_friction, end_pressure;        ///< at the next local minimum (or the last sample)
  double detected_time;     ///< the first sample at least the threshold below the maximum, s
  double drop;              ///< start_friction - end_friction (>= the threshold), 1
  double peak_slip_speed;   ///< the largest |v_x| of the samples from start to end, m/s
  double porosity_min, porosity_max;  ///< bulk porosity range over those samples (1)
  bool closed;              ///< false: the series ended before mu_app rose again
};

/// What a scan of a series finds.
struct FailureScan {
  std::vector<FailureWindow> closed;  ///< the windows whose minimum is followed by a rise, in time order
  std::optional<FailureWindow> open;  ///< a qualifying drop still falling at the last sample
  /// Index of the current local-maximum candidate (the first sample of the ascent in progress
  /// or of the open window): a later scan of the series from here on finds the same windows
  /// after it, so the samples before it may be dropped.
  std::size_t keep_from = 0;
};

/// Scans `series` (time order) for failure windows of at least `threshold` (> 0): each rise
/// after a fall starts a new local maximum (the maximum of its ascent); a sample at least
/// `threshold` below it opens a window, which closes at the last sample before mu_app rises
/// again. Local extrema are those of the samples: noise at the sampling interval makes extrema.
FailureScan scan_failure_windows(const std::vector<ShearSample>& series, double threshold);

}  // namespace quicksand::shear
