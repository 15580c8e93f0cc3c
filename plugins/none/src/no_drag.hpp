#pragma once
#include "quicksand/interfaces/drag_law.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::none {

/// No drag: f = 0 kg/s for every particle.
class NoDrag final : public DragLaw {
 public:
  explicit NoDrag(Parameters&) {}
  double coefficient(const DragInput&) const override { return 0.0; }
};

}  // namespace quicksand::none
