#include "plate_force_ramp.hpp"

#include <fmt/format.h>

#include "plate_force_ramp_kernel.hpp"
#include "quicksand/errors.hpp"

namespace example_controller {
namespace {

// The index of the plate called `name`, or state.plates.size().
std::size_t find_plate(const quicksand::SimulationState& state, const std::string& name) {
  std::size_t k = 0;
  while (k < state.plates.size() && state.plates[k].name != name) ++k;
  return k;
}

}  // namespace

PlateForceRamp::PlateForceRamp(quicksand::Parameters& params)
    : plate_(params.string("plate")), ramp_time_(params.number("ramp_time")) {
  const auto f = params.numbers("force", 3);
  force_ = {f[0], f[1], f[2]};
}

void PlateForceRamp::check(const quicksand::SimulationState& state) const {
  if (find_plate(state, plate_) < state.plates.size()) return;
  std::string names;
  for (const auto& p : state.plates) names += (names.empty() ? "" : ", ") + p.name;
  throw quicksand::ParameterError(
      {"/plate",
       fmt::format("the case has no plate \"{}\"", plate_),
       {names.empty() ? "it defines no plates (/domain/plates)" : "plates: " + names}});
}

void PlateForceRamp::initialize(quicksand::SimulationState& state, const quicksand::RunContext&) {
  index_ = find_plate(state, plate_);
  apply(state);
}

void PlateForceRamp::apply(quicksand::SimulationState& state) {
  state.plates[index_].external_force = ramp_force(force_, ramp_time_, state.step.time);
}

}  // namespace example_controller
