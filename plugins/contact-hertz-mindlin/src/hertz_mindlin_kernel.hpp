#pragma once
#include <cmath>

#include "contact_kernel.hpp"

namespace quicksand::contact {

/// Coefficients of one material pair for the Hertz-Mindlin law.
struct HertzMindlinCoefficients {
  double e_star;          ///< E*, 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j, Pa
  double g_star;          ///< G*, 1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j, Pa
  double friction;        ///< Coulomb coefficient mu
  double damping;         ///< alpha in F_d = alpha sqrt(m* k) delta^(1/4) v_n, k = 4/3 E* sqrt(R*)
  double tangential_factor;  ///< k_t = factor G* sqrt(R* delta): 8 (Mindlin, as in MFIX-DEM) or 16/3
};

/// Hertz normal force with a dashpot, clipped at zero, and a Mindlin tangential spring and
/// dashpot with the same damping ratio under a Coulomb cap. `spring` (3 doubles) is the stored
/// tangential displacement, grown by `in.velocity` dt; the dashpots act on `in.dashpot_velocity`.
/// Hertz (1882); Mindlin (1949); dashpot as in Tsuji et al. (1992).
inline ContactOutput hertz_mindlin(const ContactInput& in, const HertzMindlinCoefficients& c, double* spring) {
  ContactOutput out;
  double v_t[3], slip[3];  // the dashpots' tangential velocity; the step's tangential velocity
  const double vn = split_velocity(in.dashpot_velocity, in.normal, v_t);
  split_velocity(in.velocity, in.normal, slip);
  const double root = std::sqrt(in.r_eff * in.overlap);  // contact radius a = sqrt(R* delta)
  // k delta^(3/2) with k = 4/3 E* sqrt(R*) is 4/3 E* a delta.
  const double elastic = 4.0 / 3.0 * c.e_star * root * in.overlap;
  // alpha sqrt(m* k) delta^(1/4) = alpha sqrt(m* S_n / 1.5) with S_n = 2 E* a: the damping ratio
  // that the tangential dashpot shares, with S_t = k_t.
  const double mass_ratio = c.damping * c.damping * in.m_eff / 1.5;  // alpha^2 m* / 1.5
  const double cn = std::sqrt(mass_ratio * 2.0 * c.e_star * root);
  const double total = elastic + cn * vn;
  out.normal_force = total > 0.0 ? total : 0.0;  // never attractive (an inline max: std::fmax is a libm call)
  const double kt = c.tangential_factor * c.g_star * root;
  const double ct = std::sqrt(mass_ratio * kt);
  advance_spring(spring, in.normal, slip, in.dt);
  coulomb_tangential(spring, v_t, kt, ct, c.friction, out.normal_force, out.tangential);
  return out;
}

}  // namespace quicksand::contact
