#include "shear_velocity.hpp"

#include "plate_lookup.hpp"

namespace quicksand::shear {

ShearVelocity::ShearVelocity(Parameters& params)
    : plate_name_(params.string("plate")), velocity_(TimeFunction::from_json(params.raw("velocity"), "/velocity")) {}

void ShearVelocity::check(const SimulationState& state) const { plate_index(state.plates, plate_name_); }

void ShearVelocity::initialize(SimulationState& state, const RunContext&) { plate_ = plate_index(state.plates, plate_name_); }

void ShearVelocity::apply(SimulationState& state) {
  RigidPlate& plate = state.plates[plate_];
  plate.axis[0] = PlateAxis::prescribed;
  plate.velocity[0] = velocity_(state.step.time);
}

ShearStress::ShearStress(Parameters& params)
    : plate_name_(params.string("plate")), stress_(TimeFunction::from_json(params.raw("stress"), "/stress")) {}

void ShearStress::check(const SimulationState& state) const { plate_index(state.plates, plate_name_); }

void ShearStress::initialize(SimulationState& state, const RunContext&) { plate_ = plate_index(state.plates, plate_name_); }

void ShearStress::apply(SimulationState& state) {
  RigidPlate& plate = state.plates[plate_];
  plate.axis[0] = PlateAxis::free;
  plate.external_force[0] = stress_(state.step.time) * plate.area;
}

PorePressure::PorePressure(Parameters& params) : pressure_(TimeFunction::from_json(params.raw("pressure"), "/pressure")) {}

void PorePressure::check(const SimulationState& state) const {
  if (!state.fluid.active)
    throw ParameterError({"", "controller.pore_pressure needs a fluid, and the case has none", {"select a /fluid solver and a /grid"}});
}

void PorePressure::initialize(SimulationState& state, const RunContext&) {
  state.fluid.base_pressure_controlled = true;
  state.fluid.base_pressure = pressure_(state.step.time + state.step.fluid_dt);  // for the first fluid step
}

void PorePressure::apply(SimulationState& state) {
  // The solver uses it at the start of the next fluid step for that step's end (backward Euler).
  state.fluid.base_pressure = pressure_(state.step.time + state.step.fluid_dt);
}

}  // namespace quicksand::shear
