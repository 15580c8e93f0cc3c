#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace quicksand {

/// One `--set /json/pointer=VALUE` override (VALUE parsed as JSON, else taken as a string).
struct Override {
  std::string text;       ///< as given on the command line
  std::string pointer;    ///< where it writes
  nlohmann::json value;   ///< what it writes
};

/// Parses "POINTER=VALUE"; throws ConfigError for a malformed override.
Override parse_override(const std::string& text);
/// Reads a case file; throws ConfigError naming the line and column of a JSON syntax error.
nlohmann::json read_case_file(const std::filesystem::path& file);
/// Writes each override into `doc`, creating missing parent objects.
void apply_overrides(nlohmann::json& doc, const std::vector<Override>& overrides);

}  // namespace quicksand
