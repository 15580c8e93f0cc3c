#pragma once
#include <cmath>

#include "single_sphere_kernel.hpp"

// Wen & Yu (1966), as MFIX implements it (docs/theory.md §4.4).
namespace quicksand::drag {

/// beta / eps_s of Wen & Yu, kg/(m^3 s) (>= 0): (3/4) C_D |u| eps rho eps^-2.65 / d with the
/// Schiller-Naumann C_D at Re_eps = eps rho d |u| / mu, written as (3/4) (C_D Re_eps) mu
/// eps^-2.65 / d^2 so that it is 18 mu eps^-2.65 / d^2 at |u| = 0. Fitted to Richardson-Zaki
/// sedimentation data: meant for dilute suspensions (eps > ~0.8), MFIX uses it at any eps.
/// Wen & Yu (1966) Chem. Eng. Prog. Symp. Ser. 62:100.
inline double wen_yu_beta_over_eps_s(const DragInput& in) {
  const double eps = in.fluid_fraction;
  const double re =
      eps * reynolds_number(in.fluid_density, in.diameter, in.slip_speed, in.fluid_viscosity);
  return 0.75 * schiller_naumann_cd_re(re) * in.fluid_viscosity * std::pow(eps, -2.65) /
         (in.diameter * in.diameter);
}

}  // namespace quicksand::drag
