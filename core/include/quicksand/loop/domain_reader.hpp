#pragma once
#include <nlohmann/json_fwd.hpp>

#include "quicksand/state/domain.hpp"
#include "quicksand/state/material_table.hpp"

namespace quicksand {

/// Reads the validated `domain` and `walls` of a resolved case (wall normals normalised).
/// Throws ParameterError (pointer into the case) for a zero normal or an empty periodic axis.
Domain read_domain(const nlohmann::json& resolved, const MaterialTable& materials);
/// Reads a validated `grid` object; throws ParameterError when a bound names both or neither
/// of a plate and a height.
GridSpec read_grid(const nlohmann::json& grid);

}  // namespace quicksand
