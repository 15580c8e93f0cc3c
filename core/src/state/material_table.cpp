#include "quicksand/state/material_table.hpp"

#include <nlohmann/json.hpp>

namespace quicksand {

MaterialTable MaterialTable::from_json(const nlohmann::json& materials) {
  MaterialTable table;
  for (const auto& [name, m] : materials.items()) {
    table.materials_.push_back(Material{name, m.at("density").get<double>(),
                                        m.value("youngs_modulus", 0.0),  // 0: not given
                                        m.value("poisson_ratio", 0.0),
                                        m.at("friction").get<double>(),
                                        m.at("restitution").get<double>(),
                                        m.at("rolling_friction").get<double>()});
  }
  return table;
}

std::optional<std::int32_t> MaterialTable::index_of(std::string_view name) const {
  for (std::size_t i = 0; i < materials_.size(); ++i)
    if (materials_[i].name == name) return static_cast<std::int32_t>(i);
  return std::nullopt;
}

}  // namespace quicksand
