#pragma once
#include <cmath>
#include <numbers>

namespace quicksand::dem {

/// Rayleigh-wave time step of a sphere, s: dt_R = pi R sqrt(rho / G) / (0.1631 nu + 0.8766),
/// R radius (m), density rho (kg/m^3), shear modulus G (Pa), Poisson ratio nu.
/// Reference: Li, Xu & Thornton (2005), Powder Technol. 160; as used by YADE and LIGGGHTS.
inline double rayleigh_time(double radius, double density, double shear_modulus,
                            double poisson_ratio) {
  return std::numbers::pi * radius * std::sqrt(density / shear_modulus) /
         (0.1631 * poisson_ratio + 0.8766);
}

}  // namespace quicksand::dem
