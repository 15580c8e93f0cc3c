#pragma once
#include <algorithm>

namespace quicksand::shear {

/// Velocity of a servo-controlled plate, m/s (positive away from the layer): the plate moves
/// so that, with the contacts' stiffness `stiffness` (N/m, the sum over its contacts), the
/// stress error `error` (measured minus target, Pa, compression positive) over the area `area`
/// (m^2) shrinks by the fraction `gain` per step of `dt` s, capped at `max_speed`. With no
/// contact it approaches the layer at `max_speed`. The servo of YADE's and LIGGGHTS' shear
/// cells (e.g. Thornton 2000, Geotechnique 50:43).
inline double servo_velocity(double error, double stiffness, double area, double gain, double dt, double max_speed) {
  if (!(stiffness > 0)) return -max_speed;
  return std::clamp(gain * error * area / (stiffness * dt), -max_speed, max_speed);
}

}  // namespace quicksand::shear
