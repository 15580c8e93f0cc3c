#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "summary_column.hpp"

namespace quicksand::cli::study {

/// One case of a study: a stage's case file with one combination of its matrix.
struct StudyCase {
  std::string stage;
  std::string name;                       ///< "key-value_key-value", or "case" without a matrix
  nlohmann::json variables;               ///< the combination, {key: value}
  std::filesystem::path output;           ///< its output folder
};

/// Where a stage's cases start: nothing (their own sources), a checkpoint file, or the stage
/// checkpoint of an earlier stage's case.
struct StageSource {
  std::filesystem::path file;                      ///< a checkpoint, or empty
  std::string stage;                               ///< an earlier stage, or empty
  nlohmann::json where = nlohmann::json::object(); ///< values of that stage's keys picking its case
  bool empty() const { return file.empty() && stage.empty(); }
};

/// A stage: a case file run for every combination of its matrix (schemas/study.schema.json).
struct Stage {
  std::string name;
  std::filesystem::path case_file;
  StageSource from;
  std::vector<std::string> resets;
  nlohmann::json matrix = nlohmann::json::object();
  nlohmann::json set = nlohmann::json::object();  ///< pointer -> value, "= expr" or "${...}" strings
  bool mohr_coulomb = false;
  std::vector<SummaryColumn> summary;     ///< the columns its cases add to the summary
  std::vector<StudyCase> cases;           ///< filled by make_plan
};

/// A whole study file, its stages expanded into cases.
struct StudyPlan {
  std::filesystem::path file, output;
  std::size_t jobs = 1;
  nlohmann::json launcher = nlohmann::json::object();  ///< the "launcher" block, defaults filled
  std::vector<Stage> stages;
};

/// Reads a study file, validates it against schemas/study.schema.json and its references (case
/// files, earlier stages, one matching case per reference; ConfigError naming the JSON pointer),
/// and expands each stage's matrix (the Cartesian product, keys in alphabetical order).
StudyPlan make_plan(const std::filesystem::path& file);

/// The case of the earlier stage `stage` that `c` refers to: the one whose variables agree with
/// `where` and, on the keys they share, with `c`'s. Throws std::invalid_argument when none or
/// more than one does.
const StudyCase& referred_case(const StudyPlan& plan, const std::string& stage, const nlohmann::json& where,
                               const StudyCase& c);

/// The stage names a set value's "${stage:NAME}" tokens refer to, in order.
std::vector<std::string> stage_tokens(const std::string& text);

}  // namespace quicksand::cli::study
