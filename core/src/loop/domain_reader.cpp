#include "quicksand/loop/domain_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "quicksand/errors.hpp"

namespace quicksand {

Domain read_domain(const nlohmann::json& resolved, const MaterialTable& materials) {
  Domain d;
  const auto& box = resolved.at("domain");
  d.box.lower = box.at("lower").get<std::array<double, 3>>();
  d.box.upper = box.at("upper").get<std::array<double, 3>>();
  d.box.periodic = box.at("periodic").get<std::array<bool, 3>>();
  for (int k = 0; k < 3; ++k)
    if (d.box.periodic[k] && !(d.box.length(k) > 0))
      throw ParameterError({"/domain/upper", fmt::format("the box is periodic along {} but has no length there", "xyz"[k]),
                            {"set /domain/lower and /domain/upper so that upper > lower along each periodic axis"}});
  const auto& walls = resolved.at("walls");
  for (std::size_t w = 0; w < walls.size(); ++w) {
    Wall wall;
    wall.point = walls[w].at("point").get<std::array<double, 3>>();
    wall.velocity = walls[w].at("velocity").get<std::array<double, 3>>();
    auto n = walls[w].at("normal").get<std::array<double, 3>>();
    const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(length > 0))
      throw ParameterError({fmt::format("/walls/{}/normal", w), "the wall normal is zero", {"give a non-zero normal"}});
    for (int k = 0; k < 3; ++k) wall.normal[k] = n[k] / length;
    wall.material = materials.index_of(walls[w].at("material").get<std::string>()).value();
    d.walls.push_back(wall);
  }
  return d;
}

}  // namespace quicksand
