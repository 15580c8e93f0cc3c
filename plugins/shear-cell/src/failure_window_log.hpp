#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "failure_windows.hpp"
#include "quicksand/io/binary_stream.hpp"

namespace quicksand::shear {

/// The failure windows of a run so far, fed one sample at a time: it keeps only the samples
/// from the current local-maximum candidate on (scan_failure_windows()'s keep_from) and the
/// windows already closed, so that its state stays small and goes into a checkpoint whole.
class FailureWindowLog {
 public:
  /// What one sample changed.
  struct Change {
    bool opened = false;  ///< a window was opened (its drop reached the threshold) at this sample
    bool closed = false;  ///< a window was closed (mu_app rose after its minimum) at this sample
  };

  explicit FailureWindowLog(double threshold) : threshold_(threshold) {}

  /// Takes one sample (time order).
  Change add(const ShearSample& sample) {
    pending_.push_back(sample);
    const bool was_open = open_.has_value();
    FailureScan scan = scan_failure_windows(pending_, threshold_);
    Change change;
    change.closed = !scan.closed.empty();
    windows_.insert(windows_.end(), scan.closed.begin(), scan.closed.end());
    open_ = scan.open;
    change.opened = open_ && !was_open;
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(scan.keep_from));
    return change;
  }
  /// The smallest drop that counts (1).
  double threshold() const { return threshold_; }
  /// The time of the current local-maximum candidate (s), none before the first sample.
  std::optional<double> candidate_time() const {
    return pending_.empty() ? std::nullopt : std::optional<double>(pending_.front().time);
  }
  /// The closed windows, in time order.
  const std::vector<FailureWindow>& closed() const { return windows_; }
  /// The window still falling at the last sample, if any.
  const std::optional<FailureWindow>& open() const { return open_; }
  /// The closed windows followed by the open one.
  std::vector<FailureWindow> all() const {
    std::vector<FailureWindow> w = windows_;
    if (open_) w.push_back(*open_);
    return w;
  }

  /// Writes the kept samples and the windows (a checkpoint).
  void save(io::BinaryWriter& out) const {
    out.vector(pending_);
    out.value<std::uint64_t>(windows_.size());
    for (const auto& w : windows_) save_window(out, w);
    out.value<std::uint8_t>(open_.has_value());
    if (open_) save_window(out, *open_);
  }
  /// Reads what save() wrote.
  void restore(io::BinaryReader& in) {
    in.vector(pending_);
    windows_.resize(in.count(window_bytes, "the failure windows"));
    for (auto& w : windows_) restore_window(in, w);
    open_.reset();
    if (in.flag("the open failure window's flag")) restore_window(in, open_.emplace());
  }

 private:
  static constexpr std::size_t window_bytes = 11 * sizeof(double) + 1;
  // Field by field: no padding bytes in the file, and the flag read as a checked bool.
  static void save_window(io::BinaryWriter& out, const FailureWindow& w) {
    for (double v : {w.start_time, w.start_friction, w.start_pressure, w.end_time, w.end_friction, w.end_pressure,
                     w.detected_time, w.drop, w.peak_slip_speed, w.porosity_min, w.porosity_max})
      out.value(v);
    out.value<std::uint8_t>(w.closed);
  }
  static void restore_window(io::BinaryReader& in, FailureWindow& w) {
    for (double* v : {&w.start_time, &w.start_friction, &w.start_pressure, &w.end_time, &w.end_friction,
                      &w.end_pressure, &w.detected_time, &w.drop, &w.peak_slip_speed, &w.porosity_min, &w.porosity_max})
      in.value(*v);
    w.closed = in.flag("a failure window's flag");
  }

  double threshold_;
  std::vector<ShearSample> pending_;  // from the current maximum candidate on
  std::vector<FailureWindow> windows_;
  std::optional<FailureWindow> open_;
};

}  // namespace quicksand::shear
