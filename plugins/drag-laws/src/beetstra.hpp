#pragma once
#include "beetstra_kernel.hpp"
#include "quicksand/interfaces/drag_law.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::drag {

/// Beetstra-van der Hoef-Kuipers (BVK) drag, monodisperse form, f = (beta/eps_s) V_p.
/// Beetstra, van der Hoef & Kuipers (2007) AIChE J. 53:489.
class Beetstra final : public DragLaw {
 public:
  /// Has no parameters (schemas/drag/beetstra.schema.json).
  explicit Beetstra(Parameters& params);
  /// Drag coefficient f, kg/s (>= 0, finite at zero slip).
  double coefficient(const DragInput& in) const override;
};

}  // namespace quicksand::drag
