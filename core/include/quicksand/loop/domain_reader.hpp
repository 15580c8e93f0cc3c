#pragma once
#include <nlohmann/json_fwd.hpp>

#include "quicksand/state/domain.hpp"
#include "quicksand/state/material_table.hpp"

namespace quicksand {

/// Reads the validated `domain` and `walls` of a resolved case (wall normals normalised).
/// Throws ParameterError (pointer into the case) for a zero normal or an empty periodic axis.
Domain read_domain(const nlohmann::json& resolved, const MaterialTable& materials);

}  // namespace quicksand
