#include "quicksand/time_function.hpp"

#include <algorithm>
#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "quicksand/errors.hpp"

namespace quicksand {

TimeFunction TimeFunction::constant(double value) { return table({{0.0, value}}); }

TimeFunction TimeFunction::ramp(double initial, double rate, double start) {
  TimeFunction f;
  f.points_ = {{start, initial}};
  f.rate_after_ = rate;
  return f;
}

TimeFunction TimeFunction::table(std::vector<std::pair<double, double>> points) {
  TimeFunction f;
  f.points_ = std::move(points);
  return f;
}

TimeFunction TimeFunction::step(double before, double after, double at) {
  return table({{at, before}, {at, after}});  // the one place two points share a time
}

namespace {
double required(const nlohmann::json& j, const std::string& key, const std::string& type, const std::string& pointer) {
  if (!j.contains(key))
    throw ParameterError({pointer, fmt::format("a \"{}\" needs \"{}\"", type, key),
                          {"constant: value; ramp: rate (and initial, start); step: before, after, at; table: points [[t, v], ...]"}});
  return j[key].get<double>();
}
}  // namespace

TimeFunction TimeFunction::from_json(const nlohmann::json& j, const std::string& pointer) {
  const std::string type = j.at("type").get<std::string>();
  if (type == "constant") return constant(required(j, "value", type, pointer));
  if (type == "ramp") return ramp(j.value("initial", 0.0), required(j, "rate", type, pointer), j.value("start", 0.0));
  if (type == "step")
    return step(required(j, "before", type, pointer), required(j, "after", type, pointer), required(j, "at", type, pointer));
  if (!j.contains("points")) required(j, "points", type, pointer);
  std::vector<std::pair<double, double>> points;
  for (const auto& p : j.at("points")) points.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
  for (std::size_t k = 1; k < points.size(); ++k)
    if (!(points[k].first > points[k - 1].first))
      throw ParameterError({fmt::format("{}/points/{}", pointer, k),
                            fmt::format("time {} s does not follow {} s", points[k].first, points[k - 1].first),
                            {"give the points in increasing time"}});
  return table(std::move(points));
}

double TimeFunction::operator()(double time) const {
  if (points_.empty()) return 0.0;
  // The last point first: a step's two points share its time, and from then on it is `after`.
  if (time >= points_.back().first) return points_.back().second + rate_after_ * (time - points_.back().first);
  if (time <= points_.front().first) return points_.front().second;
  const auto next = std::upper_bound(points_.begin(), points_.end(), time,
                                     [](double t, const std::pair<double, double>& p) { return t < p.first; });
  const auto prev = next - 1;
  const double s = (time - prev->first) / (next->first - prev->first);
  return prev->second + s * (next->second - prev->second);
}

}  // namespace quicksand
