#include "study_plan.hpp"

#include <fmt/format.h>

#include <fstream>

#include "quicksand/errors.hpp"

namespace quicksand::cli::study {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
[[noreturn]] void refuse(const fs::path& file, const std::string& pointer, const std::string& what,
                         const std::string& allowed) {
  throw ConfigError(file.string(), {{pointer, what, {allowed}}});
}

std::string value_text(const json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// Every combination of the matrix's lists, the last key varying fastest.
std::vector<json> combinations(const json& matrix) {
  std::vector<json> out{json::object()};
  for (const auto& [key, values] : matrix.items()) {
    std::vector<json> next;
    for (const auto& partial : out)
      for (const auto& v : values) {
        json c = partial;
        c[key] = v;
        next.push_back(c);
      }
    out = next;
  }
  return out;
}

std::string case_name(const json& variables) {
  if (variables.empty()) return "case";
  std::string name;
  for (const auto& [key, v] : variables.items()) name += (name.empty() ? "" : "_") + key + "-" + value_text(v);
  return name;
}
}  // namespace

StudyPlan make_plan(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string(), {{"", "cannot open the study file", {}}});
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw ConfigError(file.string(), {{"", "not valid JSON", {e.what()}}});
  }
  const fs::path dir = fs::absolute(file).parent_path();
  StudyPlan plan;
  plan.file = fs::absolute(file);
  for (const auto& [key, v] : doc.items())
    if (key != "description" && key != "jobs" && key != "output" && key != "stages")
      refuse(file, "/" + key, fmt::format("unknown key \"{}\"", key), "allowed keys: description, jobs, output, stages");
  if (doc.contains("jobs") && !(doc["jobs"].is_number_integer() && doc["jobs"].get<long long>() >= 1))
    refuse(file, "/jobs", "jobs must be an integer of at least 1", "the number of cases run at once");
  plan.jobs = doc.value("jobs", 1);
  plan.output = dir / doc.value("output", file.stem().string() + "_output");
  if (!doc.contains("stages") || !doc["stages"].is_array() || doc["stages"].empty())
    refuse(file, "/stages", "a study needs a list of stages", "[{\"name\": ..., \"case\": ...}, ...]");
  for (std::size_t s = 0; s < doc["stages"].size(); ++s) {
    const json& j = doc["stages"][s];
    const std::string at = fmt::format("/stages/{}", s);
    for (const auto& [key, v] : j.items())
      if (key != "name" && key != "case" && key != "from" && key != "reset" && key != "matrix" && key != "set" &&
          key != "mohr_coulomb")
        refuse(file, at + "/" + key, fmt::format("unknown key \"{}\"", key),
               "allowed keys: case, from, matrix, mohr_coulomb, name, reset, set");
    if (!j.contains("name") || !j["name"].is_string()) refuse(file, at + "/name", "a stage needs a name", "a string");
    if (!j.contains("case") || !j["case"].is_string())
      refuse(file, at + "/case", "a stage needs a case file", "a path relative to the study file");
    Stage stage;
    stage.name = j["name"].get<std::string>();
    for (const auto& earlier : plan.stages)
      if (earlier.name == stage.name) refuse(file, at + "/name", fmt::format("a second stage named '{}'", stage.name), "unique names");
    stage.case_file = dir / j["case"].get<std::string>();
    if (!fs::exists(stage.case_file))
      refuse(file, at + "/case", fmt::format("no case file {}", stage.case_file.string()), "a path relative to the study file");
    stage.from = j.value("from", "");
    if (!stage.from.empty() && stage.from.rfind("stage:", 0) != 0) stage.from = (dir / stage.from).string();
    if (stage.from.rfind("stage:", 0) == 0) {
      const std::string source = stage.from.substr(6);
      bool known = false;
      for (const auto& earlier : plan.stages) known = known || earlier.name == source;
      if (!known) refuse(file, at + "/from", fmt::format("no earlier stage named '{}'", source), "\"stage:NAME\" of a stage above");
    }
    for (const auto& r : j.value("reset", json::array())) stage.resets.push_back(r.get<std::string>());
    stage.matrix = j.value("matrix", json::object());
    for (const auto& [key, values] : stage.matrix.items())
      if (!values.is_array() || values.empty())
        refuse(file, at + "/matrix/" + key, "a matrix entry needs a list of values", "[v1, v2, ...]");
    stage.set = j.value("set", json::object());
    stage.mohr_coulomb = j.value("mohr_coulomb", false);
    for (const auto& variables : combinations(stage.matrix)) {
      StudyCase c{stage.name, case_name(variables), variables, {}};
      c.output = plan.output / stage.name / c.name;
      stage.cases.push_back(c);
    }
    plan.stages.push_back(stage);
  }
  return plan;
}

}  // namespace quicksand::cli::study
