#pragma once
#include <cmath>

namespace quicksand::shear {

// The dimensionless numbers of dense granular and suspension rheology (docs/theory.md §8),
// SI inputs. Shear rates enter by magnitude; a particle pressure P' <= 0 (no skeleton) gives NaN.

/// Viscous number I_v = eta_f |gamma_dot| / P' (Boyer, Guazzelli & Pouliquen 2011): eta_f in
/// Pa s, gamma_dot in 1/s, P' in Pa.
inline double viscous_number(double eta_f, double gamma_dot, double p_prime) {
  return p_prime > 0 ? eta_f * std::abs(gamma_dot) / p_prime : std::nan("");
}

/// Inertial number I = |gamma_dot| d sqrt(rho_p / P') (GDR MiDi 2004): d in m, rho_p in kg/m^3.
inline double inertial_number(double gamma_dot, double d, double rho_p, double p_prime) {
  return p_prime > 0 ? std::abs(gamma_dot) * d * std::sqrt(rho_p / p_prime) : std::nan("");
}

/// Stokes number St = I^2 / I_v = rho_p d^2 |gamma_dot| / eta_f (viscous regime for St < 1).
inline double stokes_number(double gamma_dot, double d, double rho_p, double eta_f) {
  return rho_p * d * d * std::abs(gamma_dot) / eta_f;
}

}  // namespace quicksand::shear
