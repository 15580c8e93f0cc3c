#include "gidaspow.hpp"

namespace quicksand::drag {

Gidaspow::Gidaspow(Parameters& params) : blend_(params.boolean("blend")) {}

double Gidaspow::coefficient(const DragInput& in) const {
  const double beta_over_eps_s =
      blend_ ? gidaspow_blend_beta_over_eps_s(in) : gidaspow_beta_over_eps_s(in);
  return coefficient_from_beta_over_eps_s(beta_over_eps_s, in.diameter);
}

}  // namespace quicksand::drag
