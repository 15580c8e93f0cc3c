#include "quicksand/family.hpp"

namespace quicksand {

namespace {
// Indexed by Family.
constexpr FamilyTraits family_traits[] = {
    {"contact", "contact", false, "none", "contact model"},
    {"drag", "drag", false, "none", "drag law"},
    {"fluid", "fluid", false, "none", "fluid solver"},
    {"coupling", "coupling", false, "none", "particle-grid coupling"},
    {"controller", "controllers", true, "", "boundary controller"},
    {"probe", "probes", true, "", "analysis probe"},
    {"writer", "writers", true, "", "writer"},
    {"source", "sources", true, "", "particle source"},
};
}  // namespace

const FamilyTraits& traits(Family family) { return family_traits[static_cast<int>(family)]; }

std::optional<Family> family_from_folder(std::string_view folder) {
  for (Family f : all_families)
    if (traits(f).schema_folder == folder) return f;
  return std::nullopt;
}

}  // namespace quicksand
