#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace quicksand::cli::study {

/// One case of a study: a stage's case file with one combination of its matrix.
struct StudyCase {
  std::string stage;
  std::string name;                       ///< "key-value_key-value", or "case" without a matrix
  nlohmann::json variables;               ///< the combination, {key: value}
  std::filesystem::path output;           ///< its output folder
};

/// A stage: a case file run for every combination of its matrix (schemas/study.schema.json).
struct Stage {
  std::string name;
  std::filesystem::path case_file;
  std::string from;                       ///< "", a checkpoint path, or "stage:NAME"
  std::vector<std::string> resets;
  nlohmann::json matrix = nlohmann::json::object();
  nlohmann::json set = nlohmann::json::object();  ///< pointer -> value, "= expr" or "${var}" strings
  bool mohr_coulomb = false;
  std::vector<StudyCase> cases;           ///< filled by make_plan
};

/// A whole study file, its stages expanded into cases.
struct StudyPlan {
  std::filesystem::path file, output;
  std::size_t jobs = 1;
  std::vector<Stage> stages;
};

/// Reads and validates a study file (ConfigError naming the JSON pointer on a bad one) and
/// expands each stage's matrix (the Cartesian product, keys in alphabetical order).
StudyPlan make_plan(const std::filesystem::path& file);

}  // namespace quicksand::cli::study
