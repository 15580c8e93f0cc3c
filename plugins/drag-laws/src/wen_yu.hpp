#pragma once
#include "quicksand/interfaces/drag_law.hpp"
#include "quicksand/parameters.hpp"
#include "wen_yu_kernel.hpp"

namespace quicksand::drag {

/// Wen & Yu drag: Schiller-Naumann at Re = eps rho d |u| / mu times eps^-2.65, f = (beta/eps_s)
/// V_p. Wen & Yu (1966) Chem. Eng. Prog. Symp. Ser. 62:100.
class WenYu final : public DragLaw {
 public:
  /// Has no parameters (schemas/drag/wen_yu.schema.json).
  explicit WenYu(Parameters& params);
  /// Drag coefficient f, kg/s (>= 0, finite at zero slip).
  double coefficient(const DragInput& in) const override;
};

}  // namespace quicksand::drag
