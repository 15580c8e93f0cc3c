#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace quicksand::test {

/// What a command printed (stdout and stderr apart) and its exit code.
struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// Runs `command` through the shell in `cwd`.
Outcome run_shell(const std::string& command, const std::filesystem::path& cwd);

/// A fresh, empty temporary folder, removed by the destructor.
class TempDir {
 public:
  explicit TempDir(const std::string& tag);
  ~TempDir();
  const std::filesystem::path& path() const { return path_; }
  /// Writes `doc` as `name` in the folder and returns its path.
  std::filesystem::path write(const std::string& name, const nlohmann::json& doc) const;

 private:
  std::filesystem::path path_;
};

/// A small valid case: 8 glass spheres on a lattice, the template energy probe.
nlohmann::json small_case();

/// The quicksand CLI of the build tree.
std::string cli();

/// Reads a whole file.
std::string read_file(const std::filesystem::path& file);

}  // namespace quicksand::test

namespace quicksand::test {

/// A CSV file with a header row, read as numbers by column name (text cells read as NaN).
class Csv {
 public:
  explicit Csv(const std::filesystem::path& file);
  /// Every value of column `name`.
  std::vector<double> column(const std::string& name) const;
  std::size_t rows() const { return rows_.size(); }

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<double>> rows_;
};

/// Runs `doc` with the CLI in a fresh folder of `dir` named `name`; returns the output folder
/// and fails the calling test (via the returned outcome) when the run does not succeed.
std::filesystem::path run_case(const TempDir& dir, const std::string& name, const nlohmann::json& doc,
                               Outcome* outcome = nullptr);

}  // namespace quicksand::test
