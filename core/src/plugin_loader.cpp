#include "quicksand/plugin_loader.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <boost/dll/shared_library.hpp>
#include <cstring>

#include "quicksand/errors.hpp"
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/registrar.hpp"

namespace quicksand {

namespace fs = std::filesystem;

namespace {

constexpr const char* core_build_tag = QUICKSAND_BUILD_TAG;
constexpr const char* rebuild_hint =
    "rebuild the plugin against this Quicksand: find_package(Quicksand) with "
    "CMAKE_PREFIX_PATH set to its install prefix, then quicksand_add_plugin()";

std::shared_ptr<boost::dll::shared_library> open_library(const fs::path& file) {
  try {
    return std::make_shared<boost::dll::shared_library>(
        file.string(), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    throw PluginError(fmt::format("cannot load plugin library {}\n  {}", file.string(), e.what()));
  }
}

const PluginDescriptor& read_descriptor(const boost::dll::shared_library& lib, const fs::path& file) {
  if (!lib.has("quicksand_plugin"))
    throw PluginError(fmt::format(
        "{} is not a Quicksand plugin: it exports no \"quicksand_plugin\" descriptor\n"
        "  export one with QUICKSAND_EXPORT_PLUGIN(descriptor) (see docs/plugins.md)",
        file.string()));
  const auto& d = lib.get_alias<const PluginDescriptor>("quicksand_plugin");
  if (d.abi_version != QUICKSAND_ABI_VERSION)
    throw PluginError(fmt::format(
        "plugin library {} was built for plugin ABI version {}; this quicksand has ABI version {}\n"
        "  {}",
        file.string(), d.abi_version, QUICKSAND_ABI_VERSION, rebuild_hint));
  if (std::strcmp(d.build_tag, core_build_tag) != 0)
    throw PluginError(fmt::format(
        "plugin library {} was built as \"{}\"; this quicksand was built as \"{}\"\n"
        "  the compiler, standard library, C++ standard, scalar type and -march must match\n  {}",
        file.string(), d.build_tag, core_build_tag, rebuild_hint));
  return d;
}

bool is_plugin_file(const fs::path& p) {
  const auto name = p.filename().string();
  return name.starts_with("libquicksand_") && p.extension() == ".so";
}

}  // namespace

void PluginLoader::load_file(const fs::path& library) {
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(library, ec);
  if (!fs::is_regular_file(file))
    throw PluginError(fmt::format("plugin library {} does not exist", library.string()));
  for (const auto& p : plugins_)
    if (p->library_path == file.string()) return;  // the same file found twice: loaded once

  auto lib = open_library(file);
  const PluginDescriptor& d = read_descriptor(*lib, file);
  for (const auto& p : plugins_) {
    if (p->name == d.name) {
      spdlog::warn("plugin \"{}\" at {} is not loaded: a plugin of that name was already loaded from {} "
                   "(the first one on the search path wins; rename a copied plugin)",
                   d.name, file.string(), p->library_path);
      return;
    }
  }
  auto info = std::make_shared<const PluginInfo>(
      PluginInfo{d.name, d.version, file.string(), d.build_tag});
  Registrar registrar(info, lib);
  d.register_into(registrar);
  registry_.add_all(registrar.take());
  plugins_.push_back(info);
  spdlog::debug("loaded plugin \"{}\" {} from {}", info->name, info->version, info->library_path);
}

void PluginLoader::load_folder(const fs::path& folder) {
  searched_.push_back(folder);
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.is_regular_file() && is_plugin_file(entry.path())) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) load_file(f);
}

void PluginLoader::load(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec))
    load_folder(path);
  else
    load_file(path);
}

}  // namespace quicksand
