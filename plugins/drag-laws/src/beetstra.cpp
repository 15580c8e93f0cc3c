#include "beetstra.hpp"

namespace quicksand::drag {

Beetstra::Beetstra(Parameters& /*params*/) {}

double Beetstra::coefficient(const DragInput& in) const {
  return coefficient_from_beta_over_eps_s(beetstra_beta_over_eps_s(in), in.diameter);
}

}  // namespace quicksand::drag
