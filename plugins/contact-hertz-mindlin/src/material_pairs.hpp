#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "quicksand/state/material_table.hpp"

namespace quicksand::contact {

/// One entry of a contact law's `pairs` table: values for the contacts between materials `a` and
/// `b` (in either order) that replace the mixed ones.
struct PairOverride {
  std::string a, b;
  std::optional<double> friction;          ///< Coulomb coefficient
  std::optional<double> restitution;       ///< in [0, 1]
  std::optional<double> rolling_friction;  ///< mu_r
};

/// The friction, restitution and rolling friction of one material pair, SI (dimensionless).
struct PairProperties {
  double friction, restitution, rolling_friction;
};

/// Reads the validated `pairs` array of a contact law's parameters.
std::vector<PairOverride> read_pair_overrides(const nlohmann::json& pairs);

/// The properties of contacts between materials `a` and `b`: the smaller of the two materials'
/// values (the mixing of LIGGGHTS' and MFIX's defaults), replaced by the last matching entry of
/// `overrides` where it sets one.
PairProperties pair_properties(const MaterialTable& materials, std::int32_t a, std::int32_t b,
                               const std::vector<PairOverride>& overrides);

}  // namespace quicksand::contact
