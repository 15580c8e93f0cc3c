#pragma once
#include "gidaspow_kernel.hpp"
#include "quicksand/interfaces/drag_law.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::drag {

/// Gidaspow drag: Ergun for eps <= 0.8, Wen-Yu above, or with `blend` the arctan blend of the two
/// (schemas/drag/gidaspow.schema.json). Its slow-flow permeability (the interface default) is
/// Kozeny-Carman with C = 150 for eps <= 0.8. Gidaspow (1994) Multiphase Flow and Fluidization;
/// Ergun (1952); Wen & Yu (1966); blend: Lathouwers & Bellan (2000), as cited by MFIX.
class Gidaspow final : public DragLaw {
 public:
  /// Reads `blend` (boolean: false for the switch at 0.8, true for the arctan blend).
  explicit Gidaspow(Parameters& params);
  /// f = (beta / eps_s) V_p, kg/s (> 0, finite at zero slip).
  double coefficient(const DragInput& in) const override;

 private:
  bool blend_;
};

}  // namespace quicksand::drag
