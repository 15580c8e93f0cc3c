#pragma once
#include <cmath>

#include "single_sphere_kernel.hpp"

// Beetstra, van der Hoef & Kuipers (2007), monodisperse form, as MFIX implements it (docs/theory.md
// §4.4).
namespace quicksand::drag {

/// Dimensionless drag F of Beetstra et al. (>= 1 at phi = 0): with phi = 1 - eps and
/// `re` = Re = eps rho d |u| / mu, F = 10 phi/eps^2 + eps^2 (1 + 1.5 sqrt(phi)) + 0.413 Re/(24
/// eps^2) (1/eps + 3 eps phi + 8.4 Re^-0.343) / (1 + 10^(3 phi) Re^-(1 + 4 phi)/2); the last term
/// -> 0 as Re -> 0. Fitted to lattice-Boltzmann data for phi <= 0.6 and Re <= 1000. Beetstra, van
/// der Hoef & Kuipers (2007) AIChE J. 53:489.
inline double beetstra_dimensionless_drag(double fluid_fraction, double re) {
  const double eps = fluid_fraction;
  const double phi = 1.0 - eps;
  const double viscous = 10.0 * phi / (eps * eps) + eps * eps * (1.0 + 1.5 * std::sqrt(phi));
  if (!(re > 0.0)) return viscous;
  const double numerator = 1.0 / eps + 3.0 * eps * phi + 8.4 * std::pow(re, -0.343);
  const double denominator =
      1.0 + std::pow(10.0, 3.0 * phi) * std::pow(re, -0.5 * (1.0 + 4.0 * phi));
  return viscous + 0.413 * re / (24.0 * eps * eps) * numerator / denominator;
}

/// beta / eps_s of Beetstra et al., kg/(m^3 s) (> 0): 18 mu eps F / d^2 with F from
/// beetstra_dimensionless_drag at Re = eps rho d |u| / mu. Monodisperse form (no polydisperse
/// correction). Beetstra, van der Hoef & Kuipers (2007) AIChE J. 53:489.
inline double beetstra_beta_over_eps_s(const DragInput& in) {
  const double eps = in.fluid_fraction;
  const double re =
      eps * reynolds_number(in.fluid_density, in.diameter, in.slip_speed, in.fluid_viscosity);
  return 18.0 * in.fluid_viscosity * eps * beetstra_dimensionless_drag(eps, re) /
         (in.diameter * in.diameter);
}

}  // namespace quicksand::drag
