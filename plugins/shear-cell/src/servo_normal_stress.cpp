#include "servo_normal_stress.hpp"

#include <cmath>

#include "plate_lookup.hpp"
#include "servo_kernel.hpp"

namespace quicksand::shear {

ServoNormalStress::ServoNormalStress(Parameters& params)
    : plate_name_(params.string("plate")),
      stress_(TimeFunction::from_json(params.raw("stress"), "/stress")),
      force_mode_(params.string("mode") == "force"),
      gain_(params.number("gain")),
      max_speed_(params.number("max_speed")) {}

void ServoNormalStress::check(const SimulationState& state) const { plate_index(state.plates, plate_name_); }

void ServoNormalStress::initialize(SimulationState& state, const RunContext&) {
  plate_ = plate_index(state.plates, plate_name_);
  // The layer lies below a top plate: compression pushes it up (+z).
  double plate_z = 0, others = 0;
  std::size_t n_plate = 0, n_others = 0;
  const auto& p = state.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] == static_cast<std::int32_t>(plate_)) plate_z += p.z[i], ++n_plate;
    else if (p.body[i] < 0) others += p.z[i], ++n_others;
  }
  double sums[4] = {plate_z, others, static_cast<double>(n_plate), static_cast<double>(n_others)};
  state.comm.sum(sums, 4);  // over the ranks' shares of the particles
  direction_ = (sums[2] > 0 && sums[3] > 0 && sums[0] / sums[2] < sums[1] / sums[3]) ? 1.0 : -1.0;
}

// The contacts' normal stiffness on the plate, N/m: Hertz's tangent 3/2 F / delta per contact,
// summed over the pairs with exactly one member of the plate (listed again only when the pair
// list changes: a pass over all pairs every step cost 15 % of a shear run).
double ServoNormalStress::contact_stiffness(const SimulationState& state) {
  if (!state.pairs) return 0;
  const auto& p = state.particles;
  const auto& pairs = *state.pairs;
  if (pairs.generation != pairs_generation_) {
    const auto plate = static_cast<std::int32_t>(plate_);
    plate_pairs_.clear();
    for (std::size_t k = 0; k < pairs.size(); ++k)
      if ((p.body[pairs.i[k]] == plate) != (p.body[pairs.j[k]] == plate)) plate_pairs_.push_back(k);
    pairs_generation_ = pairs.generation;
  }
  double stiffness = 0;
  for (const std::size_t k : plate_pairs_) {
    const double f = pairs.normal_force[k];
    if (!(f > 0)) continue;
    const std::size_t i = pairs.i[k], j = pairs.j[k];
    const double d = std::sqrt((p.x[j] - p.x[i]) * (p.x[j] - p.x[i]) + (p.y[j] - p.y[i]) * (p.y[j] - p.y[i]) +
                               (p.z[j] - p.z[i]) * (p.z[j] - p.z[i]));
    const double overlap = p.radius[i] + p.radius[j] - d;
    if (overlap > 0) stiffness += 1.5 * f / overlap;
  }
  return state.comm.sum(stiffness);  // each contact is listed on one rank
}

void ServoNormalStress::apply(SimulationState& state) {
  RigidPlate& plate = state.plates[plate_];
  const double target = stress_(state.step.time);
  if (force_mode_) {
    plate.axis[2] = PlateAxis::free;
    plate.external_force[2] = direction_ * target * plate.area;
    return;
  }
  plate.axis[2] = PlateAxis::prescribed;
  // Compression positive: a top plate is pushed up (+z) by the layer it loads.
  const double measured = -direction_ * (plate.contact_force[2] + plate.fluid_force[2]) / plate.area;
  const double speed = servo_velocity(measured - target, contact_stiffness(state), plate.area, gain_, state.step.dem_dt, max_speed_);
  plate.velocity[2] = -direction_ * speed;  // away from the layer when over-stressed
}

}  // namespace quicksand::shear
