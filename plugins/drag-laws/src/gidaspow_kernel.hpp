#pragma once
#include <cmath>
#include <numbers>

#include "wen_yu_kernel.hpp"

// Gidaspow's switch (and its arctan blend) between Ergun and Wen-Yu, as in MFIX (docs/theory.md
// §4.4).
namespace quicksand::drag {

/// Fluid fraction at which Gidaspow switches from Ergun (at and below) to Wen-Yu (above).
inline constexpr double gidaspow_switch_fraction = 0.8;

/// beta / eps_s of Ergun's packed-bed law, kg/(m^3 s) (> 0 for eps < 1):
/// 150 eps_s mu / (eps d^2) + 1.75 rho |u| / d. Valid for packed beds (eps below ~0.8); its slow
/// flow permeability is Kozeny-Carman with C = 150. Ergun (1952) Chem. Eng. Prog. 48:89.
inline double ergun_beta_over_eps_s(const DragInput& in) {
  const double eps = in.fluid_fraction;
  const double viscous =
      150.0 * (1.0 - eps) * in.fluid_viscosity / (eps * in.diameter * in.diameter);
  const double inertial = 1.75 * in.fluid_density * in.slip_speed / in.diameter;
  return viscous + inertial;
}

/// beta / eps_s of Gidaspow, kg/(m^3 s): Ergun for eps <= 0.8, Wen-Yu above (discontinuous at
/// 0.8). Valid for 0 < eps <= 1. Gidaspow (1994) Multiphase Flow and Fluidization, Academic Press.
inline double gidaspow_beta_over_eps_s(const DragInput& in) {
  if (in.fluid_fraction <= gidaspow_switch_fraction) return ergun_beta_over_eps_s(in);
  return wen_yu_beta_over_eps_s(in);
}

/// Weight of Wen-Yu in the blended Gidaspow law (dimensionless, in (0, 1), 1/2 at eps = 0.8):
/// phi = arctan(150 * 1.75 (eps - 0.8)) / pi + 1/2. Lu & Gidaspow (2003) Ind. Eng. Chem. Res.
/// 42:5354.
inline double gidaspow_blend_weight(double fluid_fraction) {
  return std::atan(150.0 * 1.75 * (fluid_fraction - gidaspow_switch_fraction)) / std::numbers::pi +
         0.5;
}

/// beta / eps_s of the blended Gidaspow law, kg/(m^3 s) (> 0): (1 - phi) Ergun + phi Wen-Yu, a
/// continuous version of the switch (MFIX's DRAG_GIDASPOW_BLEND). Lu & Gidaspow (2003).
inline double gidaspow_blend_beta_over_eps_s(const DragInput& in) {
  const double phi = gidaspow_blend_weight(in.fluid_fraction);
  return (1.0 - phi) * ergun_beta_over_eps_s(in) + phi * wen_yu_beta_over_eps_s(in);
}

}  // namespace quicksand::drag
