#include "cli_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <random>
#include <sstream>

namespace quicksand::test {

namespace fs = std::filesystem;

Outcome run_shell(const std::string& command, const fs::path& cwd) {
  const fs::path out = cwd / ".stdout", err = cwd / ".stderr";
  const std::string full =
      "cd '" + cwd.string() + "' && " + command + " >'" + out.string() + "' 2>'" + err.string() + "'";
  const int status = std::system(full.c_str());
  Outcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = read_file(out);
  o.err = read_file(err);
  fs::remove(out);
  fs::remove(err);
  return o;
}

TempDir::TempDir(const std::string& tag) {
  std::random_device rd;
  path_ = fs::temp_directory_path() / ("quicksand_" + tag + "_" + std::to_string(getpid()) + "_" + std::to_string(rd()));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

fs::path TempDir::write(const std::string& name, const nlohmann::json& doc) const {
  const fs::path file = path_ / name;
  std::ofstream(file) << doc.dump(2);
  return file;
}

nlohmann::json small_case() {
  return nlohmann::json::parse(R"({
    "run": {"duration": 0.001, "output": {"every": 0.0002, "progress": "none"}},
    "materials": {"glass": {"density": 2500, "youngs_modulus": 1e8, "poisson_ratio": 0.23}},
    "sources": [{"type": "lattice", "material": "glass", "diameter": 0.001, "counts": [2, 2, 2]}],
    "probes": [{"type": "template_energy"}]
  })");
}

std::string cli() { return QUICKSAND_CLI; }

std::string read_file(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace quicksand::test
