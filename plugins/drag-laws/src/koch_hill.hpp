#pragma once
#include "koch_hill_kernel.hpp"
#include "quicksand/interfaces/drag_law.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::drag {

/// Koch-Hill drag (Hill-Koch-Ladd with Benyahia's extension to all Re and phi, MFIX form),
/// f = (beta/eps_s) V_p. Hill, Koch & Ladd (2001) J. Fluid Mech. 448:213, 243; Benyahia, Syamlal &
/// O'Brien (2006) Powder Technol. 162:166.
class KochHill final : public DragLaw {
 public:
  /// Has no parameters (schemas/drag/koch_hill.schema.json).
  explicit KochHill(Parameters& params);
  /// Drag coefficient f, kg/s (>= 0, finite at zero slip).
  double coefficient(const DragInput& in) const override;
};

}  // namespace quicksand::drag
