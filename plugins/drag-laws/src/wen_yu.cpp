#include "wen_yu.hpp"

namespace quicksand::drag {

WenYu::WenYu(Parameters& /*params*/) {}

double WenYu::coefficient(const DragInput& in) const {
  return coefficient_from_beta_over_eps_s(wen_yu_beta_over_eps_s(in), in.diameter);
}

}  // namespace quicksand::drag
