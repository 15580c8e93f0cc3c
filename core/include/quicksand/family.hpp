#pragma once
#include <array>
#include <optional>
#include <string_view>

namespace quicksand {

/// The extension families: each is an interface under quicksand/interfaces/.
enum class Family {
  contact_model,
  drag_law,
  fluid_solver,
  particle_grid_coupling,
  boundary_controller,
  analysis_probe,
  writer,
  particle_source,
};

/// Every family, in the order the CLI lists them.
inline constexpr std::array<Family, 8> all_families = {
    Family::contact_model,       Family::drag_law,       Family::fluid_solver,
    Family::particle_grid_coupling, Family::boundary_controller, Family::analysis_probe,
    Family::writer,              Family::particle_source};

/// How a family appears to users: its schema folder, its case key, whether the case key holds
/// one object (with a default type) or an array of objects, and its words for messages.
struct FamilyTraits {
  std::string_view schema_folder;  ///< schemas/<schema_folder>/<type>.schema.json
  std::string_view case_key;       ///< key of the family in a case file
  bool is_list;                    ///< case key holds an array of objects
  std::string_view default_type;   ///< type used when a single-object family is absent
  std::string_view noun;           ///< "contact model", "drag law", ...
};

/// Traits of `family`.
const FamilyTraits& traits(Family family);

/// The family whose schema folder is `folder`, if any.
std::optional<Family> family_from_folder(std::string_view folder);

}  // namespace quicksand
