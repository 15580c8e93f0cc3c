#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quicksand/family.hpp"

namespace quicksand {

/// The installed schema folders (<prefix>/share/quicksand/schemas): they name every type a
/// Quicksand install provides, with the plugin that provides it (`x-plugin`), so that a type
/// whose plugin is not loaded gets a message naming that plugin.
class SchemaLibrary {
 public:
  /// Reads schemas/<family>/<type>.schema.json under each folder of `folders` (missing: skipped).
  explicit SchemaLibrary(std::vector<std::filesystem::path> folders = default_folders());
  /// The plugin that provides `type` in `family` according to the installed schemas.
  std::optional<std::string> providing_plugin(Family family, const std::string& type) const;
  /// Every type name the installed schemas know in `family`.
  std::vector<std::string> known_types(Family family) const;
  /// <bin>/../share/quicksand/schemas and the install's schema folder.
  static std::vector<std::filesystem::path> default_folders();

 private:
  struct Entry {
    Family family;
    std::string type;
    std::string plugin;
  };
  std::vector<Entry> entries_;
};

}  // namespace quicksand
