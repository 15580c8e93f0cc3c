#include "stokes_cunningham.hpp"

#include "stokes_cunningham_kernel.hpp"

namespace example_drag {

StokesCunningham::StokesCunningham(quicksand::Parameters& params)
    : mean_free_path_(params.number("mean_free_path")) {}

double StokesCunningham::coefficient(const quicksand::DragInput& in) const {
  return stokes_cunningham_coefficient(in.fluid_viscosity, in.diameter, mean_free_path_);
}

}  // namespace example_drag
