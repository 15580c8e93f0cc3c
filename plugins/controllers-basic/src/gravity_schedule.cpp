#include "gravity_schedule.hpp"

#include <fmt/format.h>

#include "quicksand/errors.hpp"

namespace quicksand::controllers {

std::array<double, 3> interpolate(const std::vector<SchedulePoint>& points, double t) {
  if (t <= points.front().time) return points.front().value;
  for (std::size_t k = 1; k < points.size(); ++k) {
    if (t > points[k].time) continue;
    const auto& a = points[k - 1];
    const auto& b = points[k];
    const double f = (t - a.time) / (b.time - a.time);
    return {a.value[0] + f * (b.value[0] - a.value[0]), a.value[1] + f * (b.value[1] - a.value[1]),
            a.value[2] + f * (b.value[2] - a.value[2])};
  }
  return points.back().value;
}

GravitySchedule::GravitySchedule(Parameters& params) {
  const auto& list = params.raw("points");
  for (std::size_t k = 0; k < list.size(); ++k) {
    SchedulePoint p{list[k].at("time").get<double>(), list[k].at("gravity").get<std::array<double, 3>>()};
    if (!points_.empty() && !(p.time > points_.back().time))
      throw ParameterError({fmt::format("/points/{}/time", k),
                            fmt::format("time {} s does not follow the previous point's {} s", p.time, points_.back().time),
                            {"list the points in increasing time"}});
    points_.push_back(p);
  }
}

void GravitySchedule::initialize(SimulationState& state, const RunContext&) { apply(state); }

void GravitySchedule::apply(SimulationState& state) { state.gravity = interpolate(points_, state.step.time); }

}  // namespace quicksand::controllers
