#include "quicksand/framework.hpp"

#include <boost/dll/runtime_symbol_info.hpp>
#include <cstdlib>
#include <sstream>

namespace quicksand {

namespace fs = std::filesystem;

namespace {
fs::path exe_dir() { return fs::path(boost::dll::program_location().parent_path().string()); }

void add_unique(std::vector<fs::path>& list, const fs::path& p) {
  std::error_code ec;
  const auto canonical = fs::weakly_canonical(p, ec);
  for (const auto& q : list)
    if (fs::weakly_canonical(q, ec) == canonical) return;
  list.push_back(p);
}
}  // namespace

Framework::Framework() = default;

std::vector<fs::path> Framework::default_plugin_path() {
  std::vector<fs::path> path;
  add_unique(path, exe_dir() / ".." / QUICKSAND_PLUGIN_SUBDIR);
  add_unique(path, fs::path(QUICKSAND_INSTALL_PLUGIN_DIR));
  if (const char* env = std::getenv("QUICKSAND_PLUGIN_PATH")) {
    std::stringstream list(env);
    for (std::string item; std::getline(list, item, ':');)
      if (!item.empty()) add_unique(path, item);
  }
  return path;
}

void Framework::load_default_plugins() {
  for (const auto& folder : default_plugin_path()) loader_.load_folder(folder);
}

std::vector<fs::path> SchemaLibrary::default_folders() {
  std::vector<fs::path> folders;
  add_unique(folders, exe_dir() / ".." / QUICKSAND_SCHEMA_SUBDIR);
  add_unique(folders, fs::path(QUICKSAND_INSTALL_SCHEMA_DIR));
  return folders;
}

}  // namespace quicksand
