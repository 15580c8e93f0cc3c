#pragma once
#include <cmath>
#include <numbers>

#include "quicksand/interfaces/drag_law.hpp"

// Single-sphere drag and the helpers every drag kernel shares. All quantities SI.
namespace quicksand::drag {

/// Volume of a sphere, m^3: V_p = pi d^3 / 6, with `diameter` d in m.
inline double sphere_volume(double diameter) {
  return std::numbers::pi / 6.0 * diameter * diameter * diameter;
}

/// Drag coefficient of one particle, kg/s, from a volumetric exchange coefficient:
/// f = (beta / eps_s) V_p with `beta_over_eps_s` in kg/(m^3 s) and `diameter` in m (docs/theory.md
/// §4.1).
inline double coefficient_from_beta_over_eps_s(double beta_over_eps_s, double diameter) {
  return beta_over_eps_s * sphere_volume(diameter);
}

/// Particle Reynolds number rho |u| d / mu (dimensionless, >= 0) of a sphere of `diameter` d [m]
/// moving at `speed` |u| [m/s] relative to a fluid of `density` rho [kg/m^3] and `viscosity` mu [Pa
/// s].
inline double reynolds_number(double density, double diameter, double speed, double viscosity) {
  return density * diameter * speed / viscosity;
}

/// Schiller & Naumann (1933) drag of an isolated sphere, as C_D Re (dimensionless, = 24 at Re = 0):
/// C_D = (24/Re)(1 + 0.15 Re^0.687) for Re <= 1000, C_D = 0.44 above (Newton regime, as in MFIX).
/// Valid for an isolated sphere below the drag crisis (Re < ~2e5). Schiller & Naumann (1933)
/// Z. Ver. Dtsch. Ing. 77:318; docs/theory.md §4.2.
inline double schiller_naumann_cd_re(double re) {
  if (re > 1000.0) return 0.44 * re;
  return 24.0 * (1.0 + 0.15 * std::pow(re, 0.687));
}

/// Dalla Valle (1948) drag of an isolated sphere, as C_D Re (dimensionless, = 23.04 at Re = 0):
/// C_D = (0.63 + 4.8/sqrt(Re))^2, i.e. C_D Re = (0.63 sqrt(Re) + 4.8)^2. Valid for Re up to ~1e4
/// (its Stokes limit is 4 % below 24/Re). Dalla Valle (1948) Micromeritics, Pitman; docs/theory.md
/// §4.2.
inline double dalla_valle_cd_re(double re) {
  const double root = 0.63 * std::sqrt(re) + 4.8;
  return root * root;
}

/// Schiller-Naumann drag coefficient of one isolated sphere, kg/s (>= 0): F = f (u_f - v_p) with
/// f = (pi/8) C_D rho d^2 |u| = (pi/8) (C_D Re) mu d, Re = rho d |u| / mu. No voidage function: the
/// fluid fraction is ignored. At |u| = 0 it is the Stokes drag 3 pi mu d. Schiller & Naumann
/// (1933).
inline double schiller_naumann_coefficient(const DragInput& in) {
  const double re =
      reynolds_number(in.fluid_density, in.diameter, in.slip_speed, in.fluid_viscosity);
  return std::numbers::pi / 8.0 * schiller_naumann_cd_re(re) * in.fluid_viscosity * in.diameter;
}

}  // namespace quicksand::drag
