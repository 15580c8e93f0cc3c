#pragma once
#include <limits>
#include <numbers>

#include "quicksand/family.hpp"
#include "quicksand/interfaces/pluggable.hpp"

namespace quicksand {

/// Local flow state seen by one particle, SI units.
struct DragInput {
  double fluid_fraction;  ///< epsilon_f, dimensionless, in (0, 1]
  double diameter;        ///< particle diameter d, m
  double slip_speed;      ///< |u_f - v_p|, m/s
  double fluid_density;   ///< rho_f, kg/m^3
  double fluid_viscosity; ///< mu_f, Pa s
};

/// An interphase drag closure. It returns the coefficient f [kg/s] in F_drag = f (u_f - v_p),
/// f = (beta / epsilon_s) V_p; it never includes the pressure-gradient force (docs/conventions.md).
class DragLaw : public Pluggable {
 public:
  static constexpr Family family = Family::drag_law;
  /// Drag coefficient f >= 0 of one particle, kg/s.
  virtual double coefficient(const DragInput& in) const = 0;

  /// Permeability the law implies in slow steady seepage, m^2: k = mu eps_f^2 / beta with
  /// beta = eps_s f / V_p (docs/theory.md §4.1), evaluated at a particle Reynolds number of 1e-8.
  /// Infinite where there is no solid (eps_f = 1) or no drag.
  virtual double slow_flow_permeability(double fluid_fraction, double diameter, double fluid_density,
                                        double fluid_viscosity) const {
    const double slip = 1e-8 * fluid_viscosity / (fluid_density * diameter);
    const double f = coefficient({fluid_fraction, diameter, slip, fluid_density, fluid_viscosity});
    const double volume = std::numbers::pi / 6.0 * diameter * diameter * diameter;
    const double beta = (1.0 - fluid_fraction) * f / volume;
    if (!(beta > 0)) return std::numeric_limits<double>::infinity();
    return fluid_viscosity * fluid_fraction * fluid_fraction / beta;
  }
};

}  // namespace quicksand
