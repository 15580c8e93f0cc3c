#include "di_felice.hpp"

namespace quicksand::drag {

DiFelice::DiFelice(Parameters& /*params*/) {}

double DiFelice::coefficient(const DragInput& in) const { return di_felice_coefficient(in); }

}  // namespace quicksand::drag
