#pragma once
#include <cmath>
#include <limits>

#include "single_sphere_kernel.hpp"

// Syamlal & O'Brien (1988) exactly as MFIX implements it (docs/theory.md §4.3).
namespace quicksand::drag {

/// The two calibration constants of Syamlal-O'Brien (MFIX keywords DRAG_C1, DRAG_D1),
/// dimensionless.
struct SyamlalOBrienConstants {
  double c1 = 0.8;   ///< B = c1 eps^1.28 for eps <= 0.85
  double d1 = 2.65;  ///< B = eps^d1 for eps > 0.85
};

/// A = eps^4.14 (dimensionless), `fluid_fraction` eps in (0, 1]. Syamlal & O'Brien (1988).
inline double syamlal_obrien_a(double fluid_fraction) { return std::pow(fluid_fraction, 4.14); }

/// B = c1 eps^1.28 for eps <= 0.85, eps^d1 above (dimensionless). With the defaults the two
/// branches meet at 0.85 to 5e-4 (0.64975 vs 0.65007). Syamlal & O'Brien (1988), MFIX form.
inline double syamlal_obrien_b(double fluid_fraction, const SyamlalOBrienConstants& c) {
  if (fluid_fraction <= 0.85) return c.c1 * std::pow(fluid_fraction, 1.28);
  return std::pow(fluid_fraction, c.d1);
}

/// Terminal-velocity ratio V_r of a particle in the suspension to an isolated one (dimensionless,
/// in (0, 1], = A at Re = 0, = 1 at eps = 1): V_r = (A - 0.06 Re + sqrt((0.06 Re)^2 +
/// 0.12 Re (2B - A) + A^2)) / 2, with `re` = rho d |u| / mu (no eps factor). Syamlal & O'Brien
/// (1988).
inline double syamlal_obrien_velocity_ratio(double fluid_fraction, double re,
                                            const SyamlalOBrienConstants& c) {
  const double a = syamlal_obrien_a(fluid_fraction);
  const double b = syamlal_obrien_b(fluid_fraction, c);
  const double s = 0.06 * re;
  return 0.5 * (a - s + std::sqrt(s * s + 0.12 * re * (2.0 * b - a) + a * a));
}

/// beta / eps_s of Syamlal-O'Brien, kg/(m^3 s) (>= 0): (3/4) mu eps (0.63 sqrt(Re/V_r) + 4.8)^2 /
/// (V_r d^2), i.e. the Dalla Valle drag at Re/V_r. Valid for 0 < eps <= 1, any Re (calibrated on
/// fluidised beds). At Re = 0 it is the limit 17.28 mu eps / (A d^2); MFIX returns 0 there instead.
/// Syamlal & O'Brien (1988) Int. J. Multiphase Flow 14:473.
inline double syamlal_obrien_beta_over_eps_s(const DragInput& in, const SyamlalOBrienConstants& c) {
  const double re =
      reynolds_number(in.fluid_density, in.diameter, in.slip_speed, in.fluid_viscosity);
  const double v_r = syamlal_obrien_velocity_ratio(in.fluid_fraction, re, c);
  return 0.75 * in.fluid_viscosity * in.fluid_fraction * dalla_valle_cd_re(re / v_r) /
         (v_r * in.diameter * in.diameter);
}

/// Permeability Syamlal-O'Brien implies as Re -> 0, m^2: k = mu eps^2 / beta = d^2 eps^5.14 /
/// (17.28 (1 - eps)), independent of c1 and d1; infinite at eps = 1. `diameter` in m.
/// docs/theory.md §4.3.
inline double syamlal_obrien_slow_flow_permeability(double fluid_fraction, double diameter) {
  const double solid_fraction = 1.0 - fluid_fraction;
  if (!(solid_fraction > 0.0)) return std::numeric_limits<double>::infinity();
  return diameter * diameter * std::pow(fluid_fraction, 5.14) / (17.28 * solid_fraction);
}

}  // namespace quicksand::drag
