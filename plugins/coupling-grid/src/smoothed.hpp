#pragma once
#include "quicksand/parameters.hpp"
#include "volume_coupling.hpp"

namespace quicksand::coupling {

/// Smoothed deposition for cells a few diameters wide: a hat kernel of half-width
/// `half_width` particle diameters, integrated over the cells (reflected at the bottom and
/// top of the fluid domain), and the same weights to interpolate back
/// (schemas/coupling/smoothed.schema.json). After the kernel methods of Sun & Xiao (2015).
class Smoothed final : public VolumeCoupling {
 public:
  explicit Smoothed(Parameters& params) : half_width_(params.number("half_width")) {}

 protected:
  AxisWeights weights_along(const Axis& axis, int, double x, double r) const override {
    return smoothed_weights(axis, x, half_width_ * 2 * r);
  }

 private:
  double half_width_;  // in particle diameters
};

}  // namespace quicksand::coupling
