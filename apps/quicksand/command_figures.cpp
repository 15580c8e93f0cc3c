// quicksand figures and quicksand plot: run the Python figures package's cli.py or plot_cli.py
// (apps/plot/figures/) with the arguments.
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"

namespace quicksand::cli {

namespace fs = std::filesystem;

namespace {

fs::path executable_folder() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : self.parent_path();
}

/// The figures package's `script`: in the share folder beside the executable (an install tree),
/// then in the source tree the executable was built from (a build tree), then at the install prefix.
std::vector<fs::path> candidate_scripts(const std::string& script) {
  std::vector<fs::path> list;
  const fs::path folder = executable_folder();
  if (!folder.empty()) list.push_back(folder / ".." / QUICKSAND_FIGURES_SUBDIR / script);
  list.push_back(fs::path(QUICKSAND_SOURCE_FIGURES_DIR) / script);
  list.push_back(fs::path(QUICKSAND_INSTALL_FIGURES_DIR) / script);
  return list;
}

/// $QUICKSAND_PYTHON, else Debian's /usr/bin/python3 (where python3-matplotlib installs), else
/// python3.
std::string python_interpreter() {
  if (const char* env = std::getenv("QUICKSAND_PYTHON"); env && *env) return env;
  std::error_code ec;
  if (fs::exists("/usr/bin/python3", ec)) return "/usr/bin/python3";
  return "python3";
}

/// Replaces the process by the Python `script_name` of the figures package with `args`; returns
/// only when it cannot.
int run_package_script(const std::string& script_name, const std::vector<std::string>& args) {
  fs::path script;
  std::error_code ec;
  for (const auto& candidate : candidate_scripts(script_name))
    if (fs::exists(candidate, ec)) {
      script = fs::weakly_canonical(candidate, ec);
      break;
    }
  if (script.empty()) {
    std::cerr << "error: the figures package (figures/" << script_name << ") is not installed; looked in:\n";
    for (const auto& candidate : candidate_scripts(script_name))
      std::cerr << "  " << candidate.string() << "\n";
    return exit_failure;
  }
  const std::string python = python_interpreter();
  std::vector<std::string> words{python, script.string()};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  execvp(python.c_str(), argv.data());
  std::cerr << "error: could not start " << python << " for " << script.string() << ": "
            << std::strerror(errno)
            << "\n  install python3 (with python3-matplotlib and python3-numpy) or set "
               "QUICKSAND_PYTHON\n";
  return exit_failure;
}

}  // namespace

int figures_command(const std::vector<std::string>& args) { return run_package_script("cli.py", args); }

int plot_command(const std::vector<std::string>& args) { return run_package_script("plot_cli.py", args); }

}  // namespace quicksand::cli
