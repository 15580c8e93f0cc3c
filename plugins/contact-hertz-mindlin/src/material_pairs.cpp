#include "material_pairs.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace quicksand::contact {

namespace {
std::optional<double> optional_number(const nlohmann::json& entry, const char* key) {
  if (!entry.contains(key)) return std::nullopt;
  return entry[key].get<double>();
}
}  // namespace

std::vector<PairOverride> read_pair_overrides(const nlohmann::json& pairs) {
  std::vector<PairOverride> out;
  for (const auto& entry : pairs) {
    const auto& names = entry.at("materials");
    out.push_back({names.at(0).get<std::string>(), names.at(1).get<std::string>(), optional_number(entry, "friction"),
                   optional_number(entry, "restitution"), optional_number(entry, "rolling_friction")});
  }
  return out;
}

PairProperties pair_properties(const MaterialTable& materials, std::int32_t a, std::int32_t b,
                               const std::vector<PairOverride>& overrides) {
  const Material &ma = materials[a], &mb = materials[b];
  PairProperties p{std::min(ma.friction, mb.friction), std::min(ma.restitution, mb.restitution),
                   std::min(ma.rolling_friction, mb.rolling_friction)};
  for (const auto& o : overrides) {
    const bool match = (o.a == ma.name && o.b == mb.name) || (o.a == mb.name && o.b == ma.name);
    if (!match) continue;
    if (o.friction) p.friction = *o.friction;
    if (o.restitution) p.restitution = *o.restitution;
    if (o.rolling_friction) p.rolling_friction = *o.rolling_friction;
  }
  return p;
}

}  // namespace quicksand::contact
