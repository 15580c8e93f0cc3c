#include "friction_schedule.hpp"

#include <fmt/format.h>

#include "quicksand/errors.hpp"

namespace quicksand::controllers {

FrictionSchedule::FrictionSchedule(Parameters& params) : material_(params.string("material")) {
  const auto& list = params.raw("points");
  for (std::size_t k = 0; k < list.size(); ++k) {
    SchedulePoint p{list[k].at("time").get<double>(), {list[k].at("friction").get<double>(), 0, 0}};
    if (!points_.empty() && !(p.time > points_.back().time))
      throw ParameterError({fmt::format("/points/{}/time", k),
                            fmt::format("time {} s does not follow the previous point's {} s", p.time, points_.back().time),
                            {"list the points in increasing time"}});
    points_.push_back(p);
  }
}

void FrictionSchedule::initialize(SimulationState& state, const RunContext&) {
  index_ = state.materials.index_of(material_).value();
  apply(state);
}

void FrictionSchedule::apply(SimulationState& state) {
  const double friction = interpolate(points_, state.step.time)[0];
  if (friction != state.materials[index_].friction) state.materials.set_friction(index_, friction);
}

}  // namespace quicksand::controllers
