#include "study_plan.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "quicksand/config/json_reader.hpp"
#include "quicksand/config/schema_check.hpp"
#include "quicksand/errors.hpp"
#include "study_summary.hpp"

namespace quicksand::cli_schemas {
std::string_view schema(std::string_view key);  // embedded by quicksand_embed_schemas()
}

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

// A stage runs one case per combination: refuse a matrix whose product is absurd before building it.
constexpr std::size_t most_cases_per_stage = 10000;
void check_matrix_size(const json& matrix, const fs::path& file, const std::string& pointer) {
  std::size_t cases = 1;
  for (const auto& [key, values] : matrix.items()) {
    const std::size_t n = values.is_array() ? values.size() : 1;
    if (n != 0 && cases > most_cases_per_stage / n)
      refuse(file, pointer, fmt::format("the matrix makes more than {} cases", most_cases_per_stage),
             fmt::format("allowed: at most {} combinations per stage; split the study into stages", most_cases_per_stage));
    cases *= n;
  }
}

std::string case_name(const json& variables) {
  if (variables.empty()) return "case";
  std::string name;
  for (const auto& [key, v] : variables.items()) name += (name.empty() ? "" : "_") + key + "-" + value_text(v);
  return name;
}

json read_validated(const fs::path& file) {
  json doc = read_json_file(file, "study file");
  static const json schema = json::parse(cli_schemas::schema("study"));
  const auto problems = check_against_schema(schema, doc, "");
  if (!problems.empty()) throw ConfigError(file.string(), problems);
  fill_defaults(schema, doc);
  return doc;
}

StageSource read_source(const json& from, const fs::path& dir) {
  StageSource s;
  if (from.is_object()) {
    s.stage = from["stage"].get<std::string>();
    s.where = from.value("where", json::object());
  } else if (const std::string text = from.get<std::string>(); text.rfind("stage:", 0) == 0) {
    s.stage = text.substr(6);
  } else {
    s.file = dir / text;
  }
  return s;
}

// Every reference of a stage to an earlier one names a stage above it and, for each case, exactly
// one of that stage's cases.
void check_references(const StudyPlan& plan, const Stage& stage, const fs::path& file, const std::string& at) {
  auto check = [&](const std::string& source, const json& where, const std::string& pointer) {
    bool known = false;
    for (const auto& earlier : plan.stages) known = known || earlier.name == source;
    if (!known) refuse(file, pointer, fmt::format("no earlier stage named '{}'", source), "a stage above this one");
    for (const auto& c : stage.cases) {
      try {
        referred_case(plan, source, where, c);
      } catch (const std::invalid_argument& e) {
        refuse(file, pointer, e.what(), "\"where\": {key: value} picking one case of that stage's matrix");
      }
    }
  };
  if (!stage.from.stage.empty()) check(stage.from.stage, stage.from.where, at + "/from");
  for (const auto& [pointer, v] : stage.set.items())
    if (v.is_string())
      for (const auto& source : stage_tokens(v.get<std::string>())) check(source, json::object(), at + "/set" + pointer);
}

// A stage's summary declarations, their keys checked together; names unique within the stage.
std::vector<SummaryColumn> read_summary_columns(const json& declarations, const fs::path& file, const std::string& at) {
  std::vector<SummaryColumn> columns;
  for (std::size_t i = 0; i < declarations.size(); ++i) {
    const std::string pointer = fmt::format("{}/{}", at, i);
    try {
      columns.push_back(summary_column(declarations[i]));
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what(), key = what.substr(0, what.find(':'));
      refuse(file, pointer + "/" + key, what.substr(what.find(':') + 2), "see stages/<i>/summary in docs/studies.md");
    }
    for (std::size_t k = 0; k + 1 < columns.size(); ++k)
      if (columns[k].name == columns.back().name)
        refuse(file, pointer + "/name", fmt::format("a second summary column named '{}'", columns.back().name), "unique names");
  }
  return columns;
}

// A declared summary column's name must not repeat a matrix key or a built-in column of summary.csv.
void check_summary_names(const StudyPlan& plan, const fs::path& file) {
  for (std::size_t s = 0; s < plan.stages.size(); ++s)
    for (std::size_t i = 0; i < plan.stages[s].summary.size(); ++i) {
      const std::string& name = plan.stages[s].summary[i].name;
      const auto built_in = built_in_summary_columns();
      bool taken = std::find(built_in.begin(), built_in.end(), name) != built_in.end();
      for (const auto& stage : plan.stages) taken = taken || stage.matrix.contains(name);
      if (taken)
        refuse(file, fmt::format("/stages/{}/summary/{}/name", s, i),
               fmt::format("'{}' is already a column of summary.csv (a matrix key or a built-in column)", name), "another name");
    }
}

Stage read_stage(const json& j, const fs::path& dir, const fs::path& file, const std::string& at, const StudyPlan& plan) {
  Stage stage;
  stage.name = j["name"].get<std::string>();
  for (const auto& earlier : plan.stages)
    if (earlier.name == stage.name) refuse(file, at + "/name", fmt::format("a second stage named '{}'", stage.name), "unique names");
  stage.case_file = dir / j["case"].get<std::string>();
  if (!fs::exists(stage.case_file))
    refuse(file, at + "/case", fmt::format("no case file {}", stage.case_file.string()), "a path relative to the study file");
  if (j.contains("from")) stage.from = read_source(j["from"], dir);
  if (!stage.from.file.empty() && !fs::exists(stage.from.file))
    refuse(file, at + "/from", fmt::format("no checkpoint file {}", stage.from.file.string()),
           "a checkpoint relative to the study file, or \"stage:NAME\"");
  for (const auto& r : j["reset"]) stage.resets.push_back(r.get<std::string>());
  stage.matrix = j["matrix"];
  check_matrix_size(stage.matrix, file, at + "/matrix");
  stage.set = j["set"];
  stage.mohr_coulomb = j["mohr_coulomb"].get<bool>();
  stage.summary = read_summary_columns(j["summary"], file, at + "/summary");
  for (const auto& variables : combinations(stage.matrix)) {
    StudyCase c{stage.name, case_name(variables), variables, {}};
    c.output = plan.output / stage.name / c.name;
    stage.cases.push_back(c);
  }
  check_references(plan, stage, file, at);
  return stage;
}
}  // namespace

StudyPlan make_plan(const fs::path& file) {
  const json doc = read_validated(file);
  const fs::path dir = fs::absolute(file).parent_path();
  StudyPlan plan;
  plan.file = fs::absolute(file);
  plan.jobs = doc["jobs"].get<std::size_t>();
  plan.launcher = doc["launcher"];
  plan.output = dir / doc.value("output", file.stem().string() + "_output");
  for (std::size_t s = 0; s < doc["stages"].size(); ++s)
    plan.stages.push_back(read_stage(doc["stages"][s], dir, file, fmt::format("/stages/{}", s), plan));
  check_summary_names(plan, file);
  return plan;
}

const StudyCase& referred_case(const StudyPlan& plan, const std::string& stage, const json& where, const StudyCase& c) {
  const StudyCase* found = nullptr;
  std::size_t matches = 0;
  for (const auto& s : plan.stages) {
    if (s.name != stage) continue;
    for (const auto& candidate : s.cases) {
      bool agrees = true;
      for (const auto& [key, v] : candidate.variables.items()) {
        if (where.contains(key)) agrees = agrees && where[key] == v;
        else if (c.variables.contains(key)) agrees = agrees && c.variables[key] == v;
      }
      for (const auto& [key, v] : where.items()) agrees = agrees && candidate.variables.contains(key);
      if (agrees) found = &candidate, ++matches;
    }
  }
  if (matches != 1)
    throw std::invalid_argument(fmt::format("{} case(s) of stage '{}' match case {}{}", matches, stage, c.name,
                                            where.empty() ? "" : " where " + where.dump()));
  return *found;
}

std::vector<std::string> stage_tokens(const std::string& text) {
  std::vector<std::string> out;
  for (std::size_t at = 0; (at = text.find("${stage:", at)) != std::string::npos;) {
    const std::size_t end = text.find('}', at);
    if (end == std::string::npos) break;
    out.push_back(text.substr(at + 8, end - at - 8));
    at = end;
  }
  return out;
}

}  // namespace quicksand::cli::study
