#include "cli_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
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

namespace quicksand::test {

Csv::Csv(const fs::path& file) {
  std::istringstream in(read_file(file));
  std::string line;
  if (std::getline(in, line)) {
    std::istringstream h(line);
    for (std::string cell; std::getline(h, cell, ',');) header_.push_back(cell);
  }
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream r(line);
    for (std::string cell; std::getline(r, cell, ',');) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      row.push_back(end != cell.c_str() ? v : std::nan(""));  // a text cell (a name) reads as NaN
    }
    if (row.size() < header_.size()) row.resize(header_.size(), std::nan(""));  // empty cells at the end of a line
    rows_.push_back(std::move(row));
  }
}

std::vector<double> Csv::column(const std::string& name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  if (it == header_.end()) throw std::out_of_range("no column " + name);
  const auto c = static_cast<std::size_t>(it - header_.begin());
  std::vector<double> out;
  for (const auto& row : rows_) out.push_back(row.at(c));
  return out;
}

fs::path run_case(const TempDir& dir, const std::string& name, const nlohmann::json& doc, Outcome* outcome) {
  dir.write(name + ".json", doc);
  const Outcome o = run_shell(cli() + " run " + name + ".json --output " + name, dir.path());
  if (outcome) *outcome = o;
  if (o.exit_code != 0) throw std::runtime_error("quicksand run " + name + " failed:\n" + o.err);
  return dir.path() / name;
}

}  // namespace quicksand::test
