#include <fmt/format.h>

#include <algorithm>
#include <boost/program_options.hpp>
#include <iostream>

#include "commands.hpp"
#include "command_line.hpp"
#include "exit_codes.hpp"
#include "logging.hpp"
#include "quicksand/framework.hpp"

namespace quicksand::cli {

namespace po = boost::program_options;

int plugins_command(const std::vector<std::string>& args) {
  po::options_description opts("usage: quicksand plugins [PATH...]\n\n"
                               "Lists every registered type: family, name, plugin, version, library and summary.\n"
                               "PATHs (libraries or folders) are loaded before the default search path: a plugin\n"
                               "they hold wins over a copy of the same name in the default folders.\n\noptions");
  opts.add_options()("help,h", "show this help");
  return guarded([&] {
    const auto parsed = parse_arguments(args, opts, "path", -1);
    if (!parsed) return static_cast<int>(exit_ok);
    const auto& vm = *parsed;
    log_to_console(false);
    Framework framework;
    if (vm.count("path"))
      for (const auto& p : vm["path"].as<std::vector<std::string>>()) framework.load_plugins(p);
    framework.load_default_plugins();
    const auto types = framework.registry().all();
    std::size_t wn = 4, wp = 6;
    for (const auto* t : types) {
      wn = std::max(wn, t->name.size());
      wp = std::max(wp, t->plugin->name.size());
    }
    std::cout << fmt::format("{:<11} {:<{}} {:<{}} {:<8} {}\n", "family", "name", wn, "plugin", wp, "version",
                             "summary / library");
    for (const auto* t : types)
      std::cout << fmt::format("{:<11} {:<{}} {:<{}} {:<8} {}\n{:<11} {:<{}} {:<{}} {:<8} {}\n",
                               traits(t->family).schema_folder, t->name, wn, t->plugin->name, wp, t->plugin->version,
                               t->summary, "", "", wn, "", wp, "", t->plugin->library_path);
    std::cout << "\nsearched:";
    for (const auto& f : framework.searched()) std::cout << "\n  " << f.lexically_normal().string();
    std::cout << "\n";
    return static_cast<int>(exit_ok);
  });
}

}  // namespace quicksand::cli
