#pragma once
#include <limits>
#include <optional>

namespace quicksand::shear {

/// The failure onset of conventions.md: the first drop of the apparent friction from a local
/// maximum to the next local minimum of at least `drop` (0.01 after Dorostkar et al. 2017).
/// Fed the samples in time order; the onset is the maximum's time, friction and pressure.
class FrictionDropDetector {
 public:
  struct Onset {
    double time;      ///< s, of the maximum
    double friction;  ///< mu_app at the maximum
    double drop;      ///< the drop reached when it was detected (>= the threshold)
    double pressure;  ///< p at the maximum, Pa (p_f)
  };

  explicit FrictionDropDetector(double drop) : threshold_(drop) {}

  /// Takes one sample; returns true when it completes the first qualifying drop.
  bool add(double time, double friction, double pressure) {
    if (onset_) return false;
    if (friction > peak_friction_) {  // a new maximum since the start (or since the last minimum)
      peak_friction_ = friction, peak_time_ = time, peak_pressure_ = pressure;
      return false;
    }
    if (peak_friction_ - friction >= threshold_) {
      onset_ = Onset{peak_time_, peak_friction_, peak_friction_ - friction, peak_pressure_};
      return true;
    }
    return false;
  }
  const std::optional<Onset>& onset() const { return onset_; }

 private:
  double threshold_;
  double peak_friction_ = -std::numeric_limits<double>::infinity();
  double peak_time_ = 0, peak_pressure_ = 0;
  std::optional<Onset> onset_;
};

}  // namespace quicksand::shear
