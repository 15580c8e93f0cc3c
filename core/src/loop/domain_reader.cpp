#include "quicksand/loop/domain_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "quicksand/errors.hpp"

namespace quicksand {

namespace {
// Refuses a plate region that is empty along an axis or that overlaps an earlier plate's.
void check_plate_region(const PlateSpec& spec, const std::vector<PlateSpec>& earlier, std::size_t k) {
  const std::string pointer = fmt::format("/plates/{}/region", k);
  for (int a = 0; a < 3; ++a)
    if (!(spec.upper[a] > spec.lower[a]))
      throw ParameterError({pointer + "/upper", fmt::format("the region is empty along {}: upper {} m <= lower {} m", "xyz"[a],
                                                            spec.upper[a], spec.lower[a]),
                            {"allowed: upper > lower along every axis"}});
  for (std::size_t j = 0; j < earlier.size(); ++j) {
    bool apart = false;
    for (int a = 0; a < 3; ++a) apart = apart || spec.lower[a] >= earlier[j].upper[a] || earlier[j].lower[a] >= spec.upper[a];
    if (!apart)
      throw ParameterError({pointer, fmt::format("the region overlaps that of /plates/{} ('{}')", j, earlier[j].plate.name),
                            {"plate regions must be disjoint: a particle belongs to one plate"}});
  }
}
}  // namespace

Domain read_domain(const nlohmann::json& resolved, const MaterialTable& materials) {
  Domain d;
  const auto& box = resolved.at("domain");
  d.box.lower = box.at("lower").get<std::array<double, 3>>();
  d.box.upper = box.at("upper").get<std::array<double, 3>>();
  d.box.periodic = box.at("periodic").get<std::array<bool, 3>>();
  for (int k = 0; k < 3; ++k)
    if (d.box.upper[k] < d.box.lower[k])
      throw ParameterError({"/domain/upper", fmt::format("the box is inverted along {}: upper {} m < lower {} m", "xyz"[k],
                                                         d.box.upper[k], d.box.lower[k]),
                            {"allowed: upper >= lower along every axis (upper > lower along a periodic one)"}});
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
    d.rigid_walls.push_back(walls[w].at("rigid").get<bool>() ? 1 : 0);
  }
  const auto& plates = resolved.at("plates");
  for (std::size_t k = 0; k < plates.size(); ++k) {
    const auto& j = plates[k];
    PlateSpec spec;
    spec.plate.name = j.at("name").get<std::string>();
    spec.lower = j.at("region").at("lower").get<std::array<double, 3>>();
    spec.upper = j.at("region").at("upper").get<std::array<double, 3>>();
    spec.plate.mass = j.contains("mass") ? j["mass"].get<double>() : 0.0;
    spec.plate.gravity = j.at("gravity").get<bool>();
    spec.plate.area = j.contains("area") ? j["area"].get<double>() : d.box.length(0) * d.box.length(1);
    const auto free = j.at("free_axes").get<std::array<bool, 3>>();
    spec.plate.velocity = j.at("velocity").get<std::array<double, 3>>();
    spec.plate.external_force = j.at("external_force").get<std::array<double, 3>>();
    for (int a = 0; a < 3; ++a) spec.plate.axis[a] = free[a] ? PlateAxis::free : PlateAxis::prescribed;
    if (!(spec.plate.area > 0))
      throw ParameterError({fmt::format("/plates/{}/area", k), "the plate has no area for its stress",
                            {"set /domain/lower and /domain/upper (the default area is the box's x-y footprint) or /area"}});
    check_plate_region(spec, d.plates, k);
    d.plates.push_back(spec);
  }
  if (resolved.contains("grid")) d.grid = read_grid(resolved["grid"]);
  return d;
}

GridSpec read_grid(const nlohmann::json& grid) {
  GridSpec spec;
  const auto& size = grid.at("cell_size");
  if (size.is_number())
    spec.cell_size.fill(size.get<double>());
  else
    spec.cell_size = size.get<std::array<double, 3>>();
  auto bound = [&](const char* name) {
    const auto& j = grid.at(name);
    if (j.contains("plate") == j.contains("z"))
      throw ParameterError({fmt::format("/grid/{}", name), "give either \"plate\" or \"z\"",
                            {"{\"plate\": NAME} follows a plate's inner surface; {\"z\": HEIGHT} is a fixed height, m"}});
    GridBound b;
    if (j.contains("plate")) b.plate = j["plate"].get<std::string>();
    if (j.contains("z")) b.z = j["z"].get<double>();
    return b;
  };
  spec.bottom = bound("bottom");
  spec.top = bound("top");
  return spec;
}

}  // namespace quicksand
