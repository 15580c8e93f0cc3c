#pragma once
#include <algorithm>
#include <cmath>

#include "single_sphere_kernel.hpp"

// Hill, Koch & Ladd (2001) as extended by Benyahia et al. (2006), as MFIX implements it
// (docs/theory.md §4.4). phi = 1 - eps is the solid fraction throughout.
namespace quicksand::drag {

/// Dense-bed limit 10 phi / (1 - phi)^3 of the Koch-Hill terms (dimensionless). Hill et al. (2001).
inline double koch_hill_dense_limit(double phi) {
  const double eps = 1.0 - phi;
  return 10.0 * phi / (eps * eps * eps);
}

/// Weight w = exp(-10 (0.4 - phi) / phi) of the dense limit (dimensionless, 0 at phi = 0).
/// Benyahia, Syamlal & O'Brien (2006) Powder Technol. 162:166.
inline double koch_hill_weight(double phi) {
  if (!(phi > 0.0)) return 0.0;
  return std::exp(-10.0 * (0.4 - phi) / phi);
}

/// Koch-Hill zero-Re form for phi < 0.4 (dimensionless, 1 at phi = 0): (1 - w) (1 + 3 sqrt(phi/2)
/// + (135/64) phi ln phi + a phi) / (1 + 0.681 phi - b phi^2 + c phi^3) + w 10 phi/(1 - phi)^3,
/// with (a, b, c) = (17.14, 8.48, 8.16) for F0 and (17.89, 11.03, 15.41) for F2. Benyahia et al.
/// (2006).
inline double koch_hill_blended_form(double phi, double a, double b, double c) {
  const double w = koch_hill_weight(phi);
  const double phi_log_phi = phi > 0.0 ? phi * std::log(phi) : 0.0;  // its limit at phi = 0
  const double top = 1.0 + 3.0 * std::sqrt(0.5 * phi) + 135.0 / 64.0 * phi_log_phi + a * phi;
  const double bottom = 1.0 + 0.681 * phi - b * phi * phi + c * phi * phi * phi;
  return (1.0 - w) * top / bottom + w * koch_hill_dense_limit(phi);
}

/// The four Koch-Hill terms at solid fraction phi (dimensionless); F0 and F1 are used only for
/// phi > 0.01. Benyahia, Syamlal & O'Brien (2006); Hill, Koch & Ladd (2001) J. Fluid Mech. 448:213,
/// 243.
struct KochHillTerms {
  double f0;  ///< zero-Re drag, low-Re branch
  double f1;  ///< Re^2 coefficient, low-Re branch
  double f2;  ///< zero-Re intercept, high-Re branch
  double f3;  ///< Re coefficient, high-Re branch
};

/// F0..F3 at solid fraction `phi` in [0, 1) (docs/theory.md §4.4 lists the branches).
inline KochHillTerms koch_hill_terms(double phi) {
  const bool dense = phi >= 0.4;
  KochHillTerms t{};
  t.f0 = dense ? koch_hill_dense_limit(phi) : koch_hill_blended_form(phi, 17.14, 8.48, 8.16);
  if (phi > 0.1)
    t.f1 = 0.11 + 5.1e-4 * std::exp(11.6 * phi);
  else if (phi > 0.01)
    t.f1 = std::sqrt(2.0 / phi) / 40.0;  // below 0.01 it is not used and stays 0
  t.f2 = dense ? koch_hill_dense_limit(phi) : koch_hill_blended_form(phi, 17.89, 11.03, 15.41);
  const double eps = 1.0 - phi;
  t.f3 = phi < 0.0953 ? 0.9351 * phi + 0.03667 : 0.0673 + 0.212 * phi + 0.0232 / std::pow(eps, 5);
  return t;
}

/// Dimensionless Koch-Hill drag F (>= 1 at phi = 0) at solid fraction `phi` in [0, 1) and
/// `re` = Re = (1/2) eps rho d |u| / mu (note the 1/2). For phi > 0.01: F = F0 + F1 Re^2 up to
/// Re_t2 = (F3 + sqrt(F3^2 - 4 F1 (F0 - F2))) / (2 F1), F2 + F3 Re above; for phi <= 0.01 (MFIX's
/// extension): F = 1 + (3/8) Re up to Re_t1 = (F2 - 1)/(3/8 - F3), F2 + F3 Re above. Continuous in
/// Re; valid for all phi < 1 and Re. Benyahia, Syamlal & O'Brien (2006) Powder Technol. 162:166.
inline double koch_hill_dimensionless_drag(double phi, double re) {
  const KochHillTerms t = koch_hill_terms(phi);
  const double high_re = t.f2 + t.f3 * re;
  if (phi <= 0.01) {
    const double re_t1 = (t.f2 - 1.0) / (3.0 / 8.0 - t.f3);
    return re <= re_t1 ? 1.0 + 3.0 / 8.0 * re : high_re;
  }
  // The discriminant stays above 0.013 for 0.01 < phi < 0.4 and is F3^2 above: clamped only
  // against rounding.
  const double discriminant = std::max(0.0, t.f3 * t.f3 - 4.0 * t.f1 * (t.f0 - t.f2));
  const double re_t2 = (t.f3 + std::sqrt(discriminant)) / (2.0 * t.f1);
  return re <= re_t2 ? t.f0 + t.f1 * re * re : high_re;
}

/// beta / eps_s of Koch-Hill, kg/(m^3 s) (> 0): F 18 mu eps^2 / d^2 with F from
/// koch_hill_dimensionless_drag at phi = 1 - eps and Re = (1/2) eps rho d |u| / mu.
/// Hill, Koch & Ladd (2001); Benyahia, Syamlal & O'Brien (2006).
inline double koch_hill_beta_over_eps_s(const DragInput& in) {
  const double eps = in.fluid_fraction;
  const double re =
      0.5 * eps * reynolds_number(in.fluid_density, in.diameter, in.slip_speed, in.fluid_viscosity);
  const double stokes = 18.0 * in.fluid_viscosity * eps * eps / (in.diameter * in.diameter);
  return koch_hill_dimensionless_drag(1.0 - eps, re) * stokes;
}

}  // namespace quicksand::drag
