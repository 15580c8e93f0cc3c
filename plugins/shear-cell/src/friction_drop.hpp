#pragma once
#include <cstdint>
#include <limits>
#include <optional>

#include "quicksand/io/binary_stream.hpp"

namespace quicksand::shear {

/// The failure onset of docs/conventions.md: the first drop of the apparent friction from a local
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
    const bool rising = friction > last_;
    if (rising && falling_) {
      // The last sample was a local minimum: the drop from the maximum before it fell short,
      // and a new ascent (and its own maximum) starts here.
      peak_friction_ = -std::numeric_limits<double>::infinity();
      falling_ = false;
    }
    if (friction < last_) falling_ = true;
    last_ = friction;
    if (friction > peak_friction_) {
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

  /// Writes the detector's state (a checkpoint).
  void save(io::BinaryWriter& out) const {
    out.value(peak_friction_), out.value(peak_time_), out.value(peak_pressure_), out.value(last_);
    out.value<std::uint8_t>(falling_), out.value<std::uint8_t>(onset_.has_value());
    if (onset_) out.value(*onset_);
  }
  /// Reads what save() wrote.
  void restore(io::BinaryReader& in) {
    in.value(peak_friction_), in.value(peak_time_), in.value(peak_pressure_), in.value(last_);
    falling_ = in.value<std::uint8_t>() != 0;
    onset_.reset();
    if (in.value<std::uint8_t>() != 0) onset_ = in.value<Onset>();
  }

 private:
  double threshold_;
  double peak_friction_ = -std::numeric_limits<double>::infinity();
  double peak_time_ = 0, peak_pressure_ = 0;
  double last_ = -std::numeric_limits<double>::infinity();  // the previous sample
  bool falling_ = false;                                     // since the last local maximum
  std::optional<Onset> onset_;
};

}  // namespace quicksand::shear
