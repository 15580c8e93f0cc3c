#pragma once
#include <filesystem>
#include <vector>

#include "quicksand/plugin_loader.hpp"
#include "quicksand/registry.hpp"
#include "quicksand/schema_library.hpp"

namespace quicksand {

/// One Quicksand instance: its own registry and loaded plugins. Instances are independent.
class Framework {
 public:
  Framework();
  Framework(const Framework&) = delete;
  Framework& operator=(const Framework&) = delete;

  /// Loads the default search path: plugins next to the running binary (<bin>/../lib/quicksand/
  /// plugins), the install's plugin folder, then each folder of QUICKSAND_PLUGIN_PATH.
  void load_default_plugins();
  /// Loads a library file or a folder of them (the paths a case lists under "plugins").
  void load_plugins(const std::filesystem::path& path) { loader_.load(path); }

  /// The types registered so far.
  const Registry& registry() const { return registry_; }
  /// The plugins loaded so far.
  const std::vector<std::shared_ptr<const PluginInfo>>& plugins() const {
    return loader_.plugins();
  }
  /// Folders searched for plugins, in order.
  const std::vector<std::filesystem::path>& searched() const { return loader_.searched(); }
  /// Installed schemas (also of plugins that are not loaded).
  const SchemaLibrary& schemas() const { return schemas_; }

  /// The default plugin folders, in search order.
  static std::vector<std::filesystem::path> default_plugin_path();

 private:
  Registry registry_;
  PluginLoader loader_{registry_};
  SchemaLibrary schemas_;
};

}  // namespace quicksand
