#include "koch_hill.hpp"

namespace quicksand::drag {

KochHill::KochHill(Parameters& /*params*/) {}

double KochHill::coefficient(const DragInput& in) const {
  return coefficient_from_beta_over_eps_s(koch_hill_beta_over_eps_s(in), in.diameter);
}

}  // namespace quicksand::drag
