#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "quicksand/registry.hpp"

namespace quicksand {

/// Loads plugin libraries into one Registry. A library is loaded once however often it is found
/// (same canonical path); the first library of a plugin name wins, and each later copy of that
/// name is skipped with a warning naming both paths.
class PluginLoader {
 public:
  explicit PluginLoader(Registry& registry) : registry_(registry) {}

  /// Loads one library; throws PluginError for a missing file, a library without a descriptor,
  /// an ABI or build-tag mismatch, or a name already registered by another plugin.
  void load_file(const std::filesystem::path& library);
  /// Loads every libquicksand_*.so in `folder` (sorted by name), and warns of each other shared
  /// library there (*.so, *.so.N: the naming rule leaves it out); a missing folder is skipped.
  void load_folder(const std::filesystem::path& folder);
  /// Loads `path`, a library file or a folder of them.
  void load(const std::filesystem::path& path);
  /// The plugins loaded so far, in load order.
  const std::vector<std::shared_ptr<const PluginInfo>>& plugins() const { return plugins_; }
  /// The folders searched so far, in order.
  const std::vector<std::filesystem::path>& searched() const { return searched_; }

 private:
  Registry& registry_;
  std::vector<std::shared_ptr<const PluginInfo>> plugins_;
  std::vector<std::filesystem::path> searched_;
};

}  // namespace quicksand
