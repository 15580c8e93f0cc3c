#include "rheology_probe.hpp"

#include <fmt/format.h>

#include <numbers>

#include "quicksand/state/layer_measures.hpp"
#include "plate_lookup.hpp"
#include "quicksand/errors.hpp"
#include "rheology_numbers.hpp"

namespace quicksand::shear {

RheologyProbe::RheologyProbe(Parameters& params)
    : top_name_(params.string("plate")),
      bottom_name_(params.has("bottom") ? params.string("bottom") : ""),
      pressure_choice_(params.string("pressure")),
      file_(params.string("file")) {
  if (params.has("viscosity")) viscosity_ = params.number("viscosity");
  if (params.has("diameter")) diameter_ = params.number("diameter");
}

void RheologyProbe::check(const SimulationState& state) const {
  plate_index(state.plates, top_name_);
  if (!bottom_name_.empty()) plate_index(state.plates, bottom_name_, "/bottom");
  if (!viscosity_ && !state.fluid.active)
    throw ParameterError({"/viscosity", "the viscous number needs a fluid viscosity, and the case has no fluid",
                          {"give viscosity (Pa s), e.g. 1e-3 for water"}});
}

void RheologyProbe::initialize(const SimulationState& state, const RunContext& run) {
  check(state);
  top_ = plate_index(state.plates, top_name_);
  if (!bottom_name_.empty()) bottom_ = plate_index(state.plates, bottom_name_, "/bottom");
  eta_ = viscosity_ ? *viscosity_ : state.fluid.fluid.viscosity;
  // d: the number mean diameter of the layer's particles; rho_p: their mass over their volume.
  const auto& p = state.particles;
  double count = 0, diameters = 0, mass = 0, volume = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.body[i] < 0) {
      count += 1, diameters += 2 * p.radius[i], mass += p.mass[i];
      volume += 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i];
    }
  d_ = diameter_ ? *diameter_ : (count > 0 ? diameters / count : 0.0);
  rho_ = volume > 0 ? mass / volume : 0.0;
  out_ = &run.files->series(file_, "time_s,shear_rate_1_s,slip_velocity_m_s,thickness_m,P_prime_Pa,mu_app,viscous_number,"
                                   "inertial_number,stokes_number,porosity");
}

void RheologyProbe::sample(const SimulationState& state) {
  const RigidPlate& plate = state.plates[top_];
  const PlateStresses s = plate_stresses(plate);
  const double mu_app = apparent_friction(s.tau, s.sigma_n, layer_pressures(state.fluid).chosen(pressure_choice_));
  const LayerBounds bounds = layer_bounds(state, top_, bottom_);
  const double slip = plate.velocity[0] - (bottom_ ? state.plates[*bottom_].velocity[0] : 0.0);
  const double rate = slip / bounds.height(), p_prime = s.sigma_c;
  *out_ << fmt::format("{:.9e},{:.9e},{:.9e},{:.9e},{:.9g},{:.9g},{:.9e},{:.9e},{:.9e},{:.9g}\n", state.step.time, rate, slip,
                       bounds.height(), p_prime, mu_app, viscous_number(eta_, rate, p_prime),
                       inertial_number(rate, d_, rho_, p_prime), stokes_number(rate, d_, rho_, eta_),
                       bulk_porosity(state, top_, bounds));
}

}  // namespace quicksand::shear
