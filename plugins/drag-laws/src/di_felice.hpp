#pragma once
#include "di_felice_kernel.hpp"
#include "quicksand/interfaces/drag_law.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::drag {

/// Di Felice drag in the eps^-chi form, f = F_d / |u| (no pressure-gradient or buoyancy part, see
/// docs/conventions.md). Di Felice (1994) Int. J. Multiphase Flow 20:153.
class DiFelice final : public DragLaw {
 public:
  /// Has no parameters (schemas/drag/di_felice.schema.json).
  explicit DiFelice(Parameters& params);
  /// Drag coefficient f, kg/s (>= 0, finite at zero slip).
  double coefficient(const DragInput& in) const override;
};

}  // namespace quicksand::drag
