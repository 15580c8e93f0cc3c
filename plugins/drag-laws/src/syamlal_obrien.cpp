#include "syamlal_obrien.hpp"

namespace quicksand::drag {

SyamlalOBrien::SyamlalOBrien(Parameters& params)
    : constants_{params.number("c1"), params.number("d1")} {}

double SyamlalOBrien::coefficient(const DragInput& in) const {
  return coefficient_from_beta_over_eps_s(syamlal_obrien_beta_over_eps_s(in, constants_),
                                          in.diameter);
}

double SyamlalOBrien::slow_flow_permeability(double fluid_fraction, double diameter,
                                             double /*fluid_density*/,
                                             double /*fluid_viscosity*/) const {
  return syamlal_obrien_slow_flow_permeability(fluid_fraction, diameter);
}

}  // namespace quicksand::drag
