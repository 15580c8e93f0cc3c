#pragma once
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <string>
#include <vector>

#include "quicksand/errors.hpp"
#include "quicksand/state/rigid_plate.hpp"

namespace quicksand::shear {

/// Index of the plate named `name`; throws ParameterError at `pointer` naming the plates there are.
inline std::size_t plate_index(const std::vector<RigidPlate>& plates, const std::string& name,
                               const std::string& pointer = "/plate") {
  for (std::size_t k = 0; k < plates.size(); ++k)
    if (plates[k].name == name) return k;
  std::vector<std::string> names;
  for (const auto& p : plates) names.push_back(p.name);
  throw ParameterError({pointer, fmt::format("there is no plate named '{}'", name),
                        {names.empty() ? std::string("the case has no /plates") : fmt::format("one of: {}", fmt::join(names, ", "))}});
}

}  // namespace quicksand::shear
