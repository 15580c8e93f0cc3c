#pragma once
#include <cmath>
#include <numbers>

#include "single_sphere_kernel.hpp"

// Di Felice (1994) in its eps^-chi form, without any pressure-gradient part (docs/theory.md §4.4).
namespace quicksand::drag {

/// Exponent chi of Di Felice's voidage function (dimensionless, in [3.05, 3.7]):
/// chi = 3.7 - 0.65 exp(-(1.5 - log10 Re_p)^2 / 2), `re` = Re_p = eps rho d |u| / mu; chi = 3.7 at
/// Re_p = 0 (its limit). Di Felice (1994) Int. J. Multiphase Flow 20:153.
inline double di_felice_exponent(double re) {
  if (!(re > 0.0)) return 3.7;
  const double x = 1.5 - std::log10(re);
  return 3.7 - 0.65 * std::exp(-0.5 * x * x);
}

/// Di Felice drag coefficient of one particle, kg/s (>= 0): f = F_d / |u| with F_d = (1/8) C_D0 rho
/// pi d^2 eps^2 |u| (u - v) eps^-chi, C_D0 the Dalla Valle C_D at Re_p = eps rho d |u| / mu, i.e.
/// f = (pi/8) (C_D0 Re_p) mu d eps^(1 - chi) (= 2.88 pi mu d eps^-2.7 at |u| = 0). The eps^-chi
/// convention: no eps^-(chi+1) and no buoyancy or pressure-gradient part. Fitted to data for
/// roughly 0.4 <= eps <= 1 and 1e-2 < Re_p < 1e4. Di Felice (1994) Int. J. Multiphase Flow 20:153.
inline double di_felice_coefficient(const DragInput& in) {
  const double eps = in.fluid_fraction;
  const double re =
      eps * reynolds_number(in.fluid_density, in.diameter, in.slip_speed, in.fluid_viscosity);
  return std::numbers::pi / 8.0 * dalla_valle_cd_re(re) * in.fluid_viscosity * in.diameter *
         std::pow(eps, 1.0 - di_felice_exponent(re));
}

}  // namespace quicksand::drag
