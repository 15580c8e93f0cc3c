#include "schiller_naumann.hpp"

namespace quicksand::drag {

SchillerNaumann::SchillerNaumann(Parameters& /*params*/) {}

double SchillerNaumann::coefficient(const DragInput& in) const {
  return schiller_naumann_coefficient(in);
}

}  // namespace quicksand::drag
