#pragma once
#include "quicksand/interfaces/drag_law.hpp"
#include "quicksand/parameters.hpp"
#include "single_sphere_kernel.hpp"

namespace quicksand::drag {

/// Schiller-Naumann drag of an isolated sphere, f = (pi/8) C_D rho d^2 |u|. It has no voidage
/// function: the fluid fraction is ignored, so it suits dilute suspensions only.
/// Schiller & Naumann (1933) Z. Ver. Dtsch. Ing. 77:318.
class SchillerNaumann final : public DragLaw {
 public:
  /// Has no parameters (schemas/drag/schiller_naumann.schema.json).
  explicit SchillerNaumann(Parameters& params);
  /// Drag coefficient f, kg/s (>= 0, finite at zero slip).
  double coefficient(const DragInput& in) const override;
};

}  // namespace quicksand::drag
