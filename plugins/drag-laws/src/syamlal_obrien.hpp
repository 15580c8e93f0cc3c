#pragma once
#include "quicksand/interfaces/drag_law.hpp"
#include "quicksand/parameters.hpp"
#include "syamlal_obrien_kernel.hpp"

namespace quicksand::drag {

/// Syamlal-O'Brien drag exactly as in MFIX: the Dalla Valle drag at Re/V_r, V_r the
/// terminal-velocity ratio (schemas/drag/syamlal_obrien.schema.json). Unlike MFIX it returns the
/// finite Re -> 0 limit at zero slip instead of 0. Syamlal & O'Brien (1988) Int. J. Multiphase Flow
/// 14:473.
class SyamlalOBrien final : public DragLaw {
 public:
  /// Reads `c1` and `d1` (dimensionless, > 0; MFIX's DRAG_C1 and DRAG_D1).
  explicit SyamlalOBrien(Parameters& params);
  /// f = (beta / eps_s) V_p, kg/s (>= 0, finite at zero slip).
  double coefficient(const DragInput& in) const override;
  /// The Re -> 0 limit d^2 eps^5.14 / (17.28 (1 - eps)), m^2, in closed form (the default,
  /// evaluated at Re = 1e-8, would be 1.7e-4 low through the sqrt(Re) term of Dalla Valle).
  double slow_flow_permeability(double fluid_fraction, double diameter, double fluid_density,
                                double fluid_viscosity) const override;

 private:
  SyamlalOBrienConstants constants_;
};

}  // namespace quicksand::drag
