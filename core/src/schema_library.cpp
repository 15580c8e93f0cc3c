#include "quicksand/schema_library.hpp"

#include <algorithm>
#include <fstream>

namespace quicksand {

namespace fs = std::filesystem;

namespace {
constexpr std::string_view schema_suffix = ".schema.json";

std::optional<std::string> plugin_of(const fs::path& file) {
  std::ifstream in(file);
  auto doc = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!doc.is_object() || !doc.contains("x-plugin") || !doc["x-plugin"].is_string())
    return std::nullopt;
  return doc["x-plugin"].get<std::string>();
}
}  // namespace

SchemaLibrary::SchemaLibrary(std::vector<fs::path> folders) {
  std::error_code ec;
  for (const auto& root : folders) {
    for (Family family : all_families) {
      const fs::path dir = root / std::string(traits(family).schema_folder);
      if (!fs::is_directory(dir, ec)) continue;
      for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const auto name = entry.path().filename().string();
        if (!name.ends_with(schema_suffix)) continue;
        auto plugin = plugin_of(entry.path());
        if (!plugin) continue;
        entries_.push_back({family, name.substr(0, name.size() - schema_suffix.size()), *plugin});
      }
    }
  }
}

std::optional<std::string> SchemaLibrary::providing_plugin(Family family,
                                                           const std::string& type) const {
  for (const auto& e : entries_)
    if (e.family == family && e.type == type) return e.plugin;
  return std::nullopt;
}

std::vector<std::string> SchemaLibrary::known_types(Family family) const {
  std::vector<std::string> out;
  for (const auto& e : entries_)
    if (e.family == family) out.push_back(e.type);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace quicksand
