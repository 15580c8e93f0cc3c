#pragma once
#include "quicksand/interfaces/drag_law.hpp"
#include "quicksand/parameters.hpp"

namespace example_drag {

/// Stokes drag with the Cunningham slip correction (schemas/drag/stokes_cunningham.schema.json):
/// f = 3 pi mu d / C_c, independent of the slip speed and of the fluid fraction. Stokes (1851);
/// Cunningham (1910); Davies (1945). Valid for Re = rho |u| d / mu << 1 and a dilute suspension.
class StokesCunningham final : public quicksand::DragLaw {
 public:
  /// Reads mean_free_path (m).
  explicit StokesCunningham(quicksand::Parameters& params);
  /// Drag coefficient f > 0, kg/s. Reads only `in` and the constant parameters: safe to call
  /// from several threads at once.
  double coefficient(const quicksand::DragInput& in) const override;

 private:
  double mean_free_path_;  ///< lambda, m
};

}  // namespace example_drag
