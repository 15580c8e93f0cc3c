#pragma once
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
/// f = (beta / epsilon_s) V_p; it never includes the pressure-gradient force (conventions.md).
class DragLaw : public Pluggable {
 public:
  static constexpr Family family = Family::drag_law;
  /// Drag coefficient f >= 0 of one particle, kg/s.
  virtual double coefficient(const DragInput& in) const = 0;
};

}  // namespace quicksand
