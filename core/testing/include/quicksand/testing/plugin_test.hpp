#pragma once
// Test support for plugin authors (docs/plugins.md, "Testing a plugin"): load the plugin under
// test into its own quicksand::Framework and check that its schemas and its code agree, run a
// case through the quicksand CLI, and compare numbers with a tolerance and a stated reason.
// Header-only, for GoogleTest; quicksand_add_plugin_test() (QuicksandPluginTest.cmake) builds a
// test with it and defines QUICKSAND_TEST_PLUGIN_LIBRARY, QUICKSAND_TEST_CLI and
// QUICKSAND_TEST_SOURCE_DIR.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "quicksand/config/schema_check.hpp"
#include "quicksand/errors.hpp"
#include "quicksand/family.hpp"
#include "quicksand/framework.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::plugin_test {

/// The plugin library the test was built for (quicksand_add_plugin_test's PLUGIN), or "".
inline std::filesystem::path plugin_library() {
#ifdef QUICKSAND_TEST_PLUGIN_LIBRARY
  return QUICKSAND_TEST_PLUGIN_LIBRARY;
#else
  return {};
#endif
}

/// The quicksand CLI the tests run: $QUICKSAND_TEST_CLI, else the one of the Quicksand the test
/// was built against.
inline std::string cli() {
  if (const char* env = std::getenv("QUICKSAND_TEST_CLI"); env && *env) return env;
#ifdef QUICKSAND_TEST_CLI
  return QUICKSAND_TEST_CLI;
#else
  return "quicksand";
#endif
}

/// The plugin under test, loaded alone into a framework of its own (no other plugin, no
/// default folders), so that its registry holds exactly the types the plugin registers.
class LoadedPlugin {
 public:
  /// Loads `library` (a plugin error, e.g. an ABI mismatch, throws PluginError).
  explicit LoadedPlugin(const std::filesystem::path& library = plugin_library())
      : framework_(std::make_unique<Framework>()) {
    framework_->load_plugins(library);
  }
  /// The framework that holds the plugin.
  Framework& framework() const { return *framework_; }
  /// Every type the plugin registered, by family then name.
  std::vector<const RegisteredType*> types() const { return framework_->registry().all(); }
  /// The type `name` of `family`; fails the test (and throws) when it is not registered.
  const RegisteredType& type(Family family, const std::string& name) const {
    const auto* t = framework_->registry().find(family, name);
    if (!t) {
      ADD_FAILURE() << "the plugin registers no " << traits(family).noun << " \"" << name << "\"";
      throw std::out_of_range(name);
    }
    return *t;
  }
  /// Builds a model of interface `I` named `name` from `params`, after filling in the defaults
  /// its schema declares and validating the result against it (a schema problem fails the
  /// test). The model keeps the library loaded.
  template <class I>
  std::shared_ptr<I> create(const std::string& name,
                            nlohmann::json params = nlohmann::json::object()) const {
    const RegisteredType& t = type(I::family, name);
    fill_defaults(t.schema, params);
    for (const auto& d : check_against_schema(t.schema, params, ""))
      ADD_FAILURE() << name << ": parameters " << params.dump() << " refused at " << d.pointer
                    << ": " << d.message;
    Parameters reader(params);
    return framework_->registry().create<I>(name, reader);
  }

 private:
  std::unique_ptr<Framework> framework_;
};

/// The parameter sets a type's schema offers for tests: each entry of its "examples", or one
/// empty object where it has none; defaults are not yet filled in.
inline std::vector<nlohmann::json> example_parameters(const RegisteredType& type) {
  std::vector<nlohmann::json> sets;
  if (type.schema.contains("examples"))
    for (const auto& e : type.schema["examples"]) sets.push_back(e);
  if (sets.empty()) sets.push_back(nlohmann::json::object());
  return sets;
}

/// The contract between a type's schema and its code, as readable problems (empty: it holds):
/// the schema has a "title" equal to the type's name, a "description", "additionalProperties":
/// false and a "description" on every property; each example set (defaults filled in) is valid;
/// the model builds from it; and its constructor reads every key, so unread() is empty (a key
/// the schema declares but the code never reads, or a misspelled read, is caught here).
inline std::vector<std::string> schema_contract_problems(const RegisteredType& type) {
  std::vector<std::string> problems;
  const auto& s = type.schema;
  const std::string who = fmt::format("{}.{}", traits(type.family).schema_folder, type.name);
  if (s.value("title", std::string()) != type.name)
    problems.push_back(who + ": its schema's \"title\" is not its name");
  if (!s.contains("description")) problems.push_back(who + ": its schema has no \"description\"");
  if (s.value("additionalProperties", true) != false)
    problems.push_back(
        who + ": its schema lacks \"additionalProperties\": false (misspelled keys would pass)");
  if (s.contains("properties"))
    for (const auto& [key, prop] : s["properties"].items())
      if (!prop.contains("description"))
        problems.push_back(who + ": property \"" + key + "\" has no \"description\"");
  for (nlohmann::json params : example_parameters(type)) {
    const std::string given = params.dump();
    fill_defaults(s, params);
    for (const auto& d : check_against_schema(s, params, ""))
      problems.push_back(fmt::format("{}: example {} is refused by the schema at {}: {}", who,
                                     given, d.pointer, d.message));
    Parameters reader(params);
    try {
      if (!type.factory(reader))
        problems.push_back(who + ": the factory returned no model for " + given);
    } catch (const ParameterError& e) {
      problems.push_back(fmt::format("{}: example {} is refused by the model at {}: {}", who, given,
                                     e.diagnostic().pointer, e.what()));
      continue;
    }
    for (const auto& key : reader.unread())
      problems.push_back(
          fmt::format("{}: schema key {} is declared but never read by the model", who, key));
  }
  return problems;
}

/// Fails the test once per problem schema_contract_problems() finds in any type of `plugin`,
/// and when the plugin registers nothing.
inline void expect_schemas_match_code(const LoadedPlugin& plugin) {
  const auto types = plugin.types();
  EXPECT_FALSE(types.empty()) << "the plugin registers no type";
  for (const auto* type : types)
    for (const auto& problem : schema_contract_problems(*type)) ADD_FAILURE() << problem;
}

/// What a `quicksand run` did: its exit code, its output folder and what it printed.
struct RunResult {
  int exit_code = -1;
  std::filesystem::path output;  ///< the run's output folder
  std::string out, err;          ///< stdout and stderr
  /// Reads `name` (a file in the output folder) whole.
  std::string file(const std::string& name) const {
    std::ifstream in(output / name);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
};

/// A fresh folder `name` (or, for "", the current test's Suite.Test) under the system's temporary
/// folder, emptied first; left in place afterwards, for reading after a failure.
inline std::filesystem::path work_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string tag =
      name.empty() && info ? std::string(info->test_suite_name()) + "." + info->name() : name;
  auto dir =
      std::filesystem::temp_directory_path() / ("quicksand-test-" + std::to_string(getuid())) / tag;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Runs `case_doc` with `quicksand run` in `dir` (written there as case.json, output in
/// dir/output, no progress bar). The plugin under test is added to the case's "plugins", so the
/// run uses this build of it even where another copy is installed. `extra` is appended to the
/// command line (e.g. "--set /run/duration=0.1"). Does not fail the test itself: check
/// exit_code (0 is a completed run; 2 a config error; docs/cases.md lists the rest).
inline RunResult run_case(nlohmann::json case_doc, const std::filesystem::path& dir,
                          const std::string& extra = "") {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  if (!plugin_library().empty())
    case_doc["plugins"].push_back(fs::absolute(plugin_library()).string());
  const fs::path case_file = dir / "case.json";
  std::ofstream(case_file) << case_doc.dump(2) << "\n";
  RunResult r;
  r.output = dir / "output";
  const std::string command = fmt::format(
      "'{}' run '{}' --output '{}' --overwrite --set /run/output/progress=none {} >'{}' 2>'{}'",
      cli(), case_file.string(), r.output.string(), extra, (dir / "stdout.txt").string(),
      (dir / "stderr.txt").string());
  const int status = std::system(command.c_str());
  r.exit_code =
      status == -1 ? -1 : (WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
  auto slurp = [](const fs::path& f) {
    std::ifstream in(f);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  r.out = slurp(dir / "stdout.txt");
  r.err = slurp(dir / "stderr.txt");
  return r;
}

/// One column of a CSV file with a header row (as probes and writers write), as numbers.
/// Fails the test and returns nothing when the file or the column is missing.
inline std::vector<double> csv_column(const std::filesystem::path& file,
                                      const std::string& column) {
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) {
    ADD_FAILURE() << "cannot read " << file;
    return {};
  }
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream s(l);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    return cells;
  };
  const auto header = split(line);
  std::size_t k = 0;
  while (k < header.size() && header[k] != column) ++k;
  if (k == header.size()) {
    ADD_FAILURE() << file << " has no column \"" << column << "\" (its header: " << line << ")";
    return {};
  }
  std::vector<double> values;
  while (std::getline(in, line)) {
    const auto cells = split(line);
    values.push_back(k < cells.size() ? std::strtod(cells[k].c_str(), nullptr) : std::nan(""));
  }
  return values;
}

/// Whether |actual - expected| <= tolerance; the failure names the expression, both values,
/// the difference against the tolerance and `reason` (why that tolerance is the right one).
inline ::testing::AssertionResult within(const char* expression, double actual, double expected,
                                         double tolerance, const std::string& reason) {
  const double diff = std::abs(actual - expected);
  if (diff <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << fmt::format(
             "{} = {:.17g}, expected {:.17g} within {:.3g} (off by {:.3g}, {:.3g} relative)\n  "
             "why this tolerance: {}",
             expression, actual, expected, tolerance, diff,
             expected != 0 ? diff / std::abs(expected) : diff, reason);
}

/// Whether |actual - expected| <= relative |expected|, with the same failure message.
inline ::testing::AssertionResult within_relative(const char* expression, double actual,
                                                  double expected, double relative,
                                                  const std::string& reason) {
  return within(expression, actual, expected, relative * std::abs(expected), reason);
}

}  // namespace quicksand::plugin_test

/// EXPECT that `actual` lies within `tolerance` (absolute, in the quantity's units) of
/// `expected`, and say why that tolerance: QUICKSAND_EXPECT_WITHIN(f, 3 * pi * mu * d, 1e-15,
/// "rounding of a closed form"). A failure reads
///   f = 0.0012, expected 0.00094247779607693795 within 1e-15 (off by 0.00026, 0.27 relative)
///     why this tolerance: rounding of a closed form
#define QUICKSAND_EXPECT_WITHIN(actual, expected, tolerance, reason)                            \
  do {                                                                                          \
    if (const auto qs_result_ = ::quicksand::plugin_test::within(#actual, (actual), (expected), \
                                                                 (tolerance), (reason));        \
        !qs_result_)                                                                            \
      ADD_FAILURE() << qs_result_.message();                                                    \
  } while (0)
/// As QUICKSAND_EXPECT_WITHIN with a tolerance relative to |expected|.
#define QUICKSAND_EXPECT_WITHIN_RELATIVE(actual, expected, relative, reason) \
  do {                                                                       \
    if (const auto qs_result_ = ::quicksand::plugin_test::within_relative(   \
            #actual, (actual), (expected), (relative), (reason));            \
        !qs_result_)                                                         \
      ADD_FAILURE() << qs_result_.message();                                 \
  } while (0)
