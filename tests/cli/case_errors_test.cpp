// Each kind of bad input, at depth two or more in a case, is refused before anything runs: the
// message names the file, the JSON pointer, the value, what is allowed and a did-you-mean; the
// exit code is 2; no output folder is made.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "cli_support.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Refusal {
  Outcome outcome;
  bool output_exists;
};

Refusal run_case(const json& doc, const std::string& extra = "") {
  TempDir dir("errors");
  dir.write("case.json", doc);
  Refusal r{run_shell(cli() + " run case.json " + extra, dir.path()), false};
  r.output_exists = fs::exists(dir.path() / "case_output");
  // `validate` refuses the same case with the same words.
  const Outcome v = run_shell(cli() + " validate case.json " + extra, dir.path());
  EXPECT_EQ(v.exit_code, r.outcome.exit_code);
  EXPECT_EQ(v.err, r.outcome.err);
  return r;
}

void expect_refused(const Refusal& r, const std::string& message) {
  EXPECT_EQ(r.outcome.exit_code, 2);
  EXPECT_EQ(r.outcome.err, message);
  EXPECT_FALSE(r.output_exists) << "a refused case must write nothing";
}

TEST(CaseErrors, UnknownKey) {
  json c = small_case();
  c["run"]["dem"] = {{"rayleigh_fractoin", 0.1}};
  expect_refused(run_case(c),
                 "config error: case.json at /run/dem/rayleigh_fractoin\n"
                 "  unknown key \"rayleigh_fractoin\"\n"
                 "  did you mean \"rayleigh_fraction\"?\n"
                 "  allowed keys: allow_unstable_time_step, dashpot_velocity, rayleigh_fraction, reorder_every, skin, skin_fraction, time_step\n");
}

TEST(CaseErrors, WrongType) {
  json c = small_case();
  c["run"]["output"]["every"] = "often";
  expect_refused(run_case(c),
                 "config error: case.json at /run/output/every\n"
                 "  wrong type: got string \"often\"\n"
                 "  allowed: a number >= 0 and <= 1e+06 [s]\n");
}

TEST(CaseErrors, OutOfRange) {
  json c = small_case();
  c["materials"]["glass"]["poisson_ratio"] = 0.7;
  expect_refused(run_case(c),
                 "config error: case.json at /materials/glass/poisson_ratio\n"
                 "  value 0.7 is out of range\n"
                 "  allowed: a number > -1 and < 0.5 [1]\n");
}

TEST(CaseErrors, BadEnum) {
  json c = small_case();
  c["run"]["output"]["progress"] = "lgo";
  expect_refused(run_case(c),
                 "config error: case.json at /run/output/progress\n"
                 "  value \"lgo\" is not one of the allowed values\n"
                 "  allowed: one of \"auto\", \"bar\", \"log\", \"none\"\n"
                 "  did you mean \"log\"?\n");
}

TEST(CaseErrors, TangentialStiffnessMfixIsNoLongerAName) {
  // 0.1 called the (16/3) G* a stiffness "mfix"; MFIX uses Mindlin's 8 G* a (docs/theory.md §2.3).
  json c = small_case();
  c["contact"] = {{"type", "hertz_mindlin"}, {"tangential_stiffness", "mfix"}};
  expect_refused(run_case(c),
                 "config error: case.json at /contact/tangential_stiffness\n"
                 "  value \"mfix\" is not one of the allowed values\n"
                 "  allowed: one of \"mindlin\", \"sixteen_thirds\"\n");
}

// The built-in particle sources, from their schema files: "a, b, c".
std::string built_in_sources() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(QUICKSAND_SOURCE_DIR) / "schemas" / "source")) {
    const auto name = e.path().filename().string();
    names.push_back(name.substr(0, name.size() - std::string(".schema.json").size()));
  }
  std::sort(names.begin(), names.end());
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

TEST(CaseErrors, UnknownTypeName) {
  json c = small_case();
  c["sources"][0]["type"] = "latice";
  expect_refused(run_case(c),
                 "config error: case.json at /sources/0/type\n"
                 "  unknown particle source \"latice\"\n"
                 "  did you mean \"lattice\"?\n"
                 "  available: " + built_in_sources() + "\n");
}

TEST(CaseErrors, ParameterOfAPluginTypeOutOfRange) {
  json c = small_case();
  c["sources"][0]["diameter"] = -0.001;
  expect_refused(run_case(c),
                 "config error: case.json at /sources/0/diameter\n"
                 "  value -0.001 is out of range\n"
                 "  allowed: a number > 0 and <= 10000 [m]\n");
}

TEST(CaseErrors, UnknownKeyOfAPluginType) {
  json c = small_case();
  c["probes"][0]["fiel"] = "e.csv";
  expect_refused(run_case(c),
                 "config error: case.json at /probes/0/fiel\n"
                 "  unknown key \"fiel\"\n"
                 "  did you mean \"file\"?\n"
                 "  allowed keys: file\n");
}

TEST(CaseErrors, MaterialThatIsNotInTheTable) {
  json c = small_case();
  c["sources"][0]["material"] = "glas";
  expect_refused(run_case(c),
                 "config error: case.json at /sources/0/material\n"
                 "  \"glas\" is not in /materials\n"
                 "  did you mean \"glass\"?\n"
                 "  defined in /materials: glass\n");
}

TEST(CaseErrors, ValueTheModelRefuses) {
  json c = small_case();
  c["sources"][0]["spacing"] = 0.0009;
  expect_refused(run_case(c),
                 "config error: case.json at /sources/0/spacing\n"
                 "  spacing 0.0009 m is smaller than the diameter 0.001 m\n"
                 "  the spheres would overlap: use a spacing of at least the diameter\n");
}

TEST(CaseErrors, SetToABadValue) {
  expect_refused(run_case(small_case(), "--set /run/duration=-1"),
                 "config error: case.json at /run/duration\n"
                 "  value -1 is out of range\n"
                 "  allowed: a number > 0 and <= 1e+06 [s]\n"
                 "  set by --set /run/duration=-1\n");
}

TEST(CaseErrors, SetTakesANonJsonValueAsAString) {
  expect_refused(run_case(small_case(), "--set /sources/0/counts/0=two"),
                 "config error: case.json at /sources/0/counts/0\n"
                 "  wrong type: got string \"two\"\n"
                 "  allowed: an integer >= 1 and <= 1000000\n"
                 "  set by --set /sources/0/counts/0=two\n");
}

TEST(CaseErrors, EveryProblemIsReportedInOneGo) {
  // The case's structure (an unknown top-level key, a value out of range) and the parameters of
  // plugin models (an unknown key of the contact law, a wrong type of a source's) are checked in
  // one pass and reported together, ordered by pointer.
  json c = small_case();
  c["colour"] = "blue";
  c["run"]["duration"] = 0;
  c["contact"] = {{"type", "linear_spring_dashpot"}, {"normal_stiffness", 1000}, {"young", 1e9}};
  c["sources"][0]["diameter"] = "big";
  expect_refused(run_case(c),
                 "config error: case.json at /colour\n"
                 "  unknown key \"colour\"\n"
                 "  allowed keys: contact, controllers, coupling, description, domain, drag, fluid, grid, materials, "
                 "plates, plugins, probes, provenance, run, sources, walls, writers\n"
                 "config error: case.json at /contact/young\n"
                 "  unknown key \"young\"\n"
                 "  allowed keys: normal_stiffness, pairs, rolling_resistance, steps_per_collision, "
                 "tangential_damping_ratio, tangential_ratio\n"
                 "config error: case.json at /run/duration\n"
                 "  value 0 is out of range\n"
                 "  allowed: a number > 0 and <= 1e+06 [s]\n"
                 "config error: case.json at /sources/0/diameter\n"
                 "  wrong type: got string \"big\"\n"
                 "  allowed: a number > 0 and <= 10000 [m]\n");
}

TEST(CaseErrors, AnUnknownTopLevelKeyIsKeptBesideANestedError) {
  json c = small_case();
  c["run"]["dem"] = {{"rayleigh_fraction", 2}};
  c["prbes"] = json::array();
  const auto r = run_case(c);
  EXPECT_EQ(r.outcome.exit_code, 2);
  EXPECT_NE(r.outcome.err.find("at /prbes\n  unknown key \"prbes\"\n  did you mean \"probes\"?"), std::string::npos)
      << r.outcome.err;
  EXPECT_NE(r.outcome.err.find("at /run/dem/rayleigh_fraction\n  value 2 is out of range"), std::string::npos)
      << r.outcome.err;
}

TEST(CaseErrors, EveryUnknownKeyOfAnObjectIsReported) {
  json c = small_case();
  c["run"]["output"]["evry"] = 1;
  c["run"]["output"]["progres"] = "bar";
  const auto r = run_case(c);
  EXPECT_EQ(r.outcome.exit_code, 2);
  EXPECT_NE(r.outcome.err.find("at /run/output/evry\n  unknown key \"evry\"\n  did you mean \"every\"?"),
            std::string::npos) << r.outcome.err;
  EXPECT_NE(r.outcome.err.find("at /run/output/progres\n  unknown key \"progres\"\n  did you mean \"progress\"?"),
            std::string::npos) << r.outcome.err;
}

TEST(CaseErrors, ParametersOfEveryModelAreCheckedWhenATypeIsUnknown) {
  json c = small_case();
  c["contact"] = {{"type", "hertz_mindlen"}};
  c["probes"][0]["fiel"] = "e.csv";
  const auto r = run_case(c);
  EXPECT_EQ(r.outcome.exit_code, 2);
  EXPECT_NE(r.outcome.err.find("at /contact/type\n  unknown contact model \"hertz_mindlen\"\n"
                               "  did you mean \"hertz_mindlin\"?"), std::string::npos) << r.outcome.err;
  EXPECT_NE(r.outcome.err.find("at /probes/0/fiel\n  unknown key \"fiel\"\n  did you mean \"file\"?"),
            std::string::npos) << r.outcome.err;
}

TEST(CaseErrors, AMissingPluginPathIsReportedWithTheOtherProblems) {
  json c = small_case();
  c["plugins"] = {"no_such_folder"};
  c["run"]["duration"] = -1;
  const auto r = run_case(c);
  EXPECT_EQ(r.outcome.exit_code, 2);
  EXPECT_NE(r.outcome.err.find("at /plugins/0\n  plugin path \"no_such_folder\" does not exist"), std::string::npos)
      << r.outcome.err;
  EXPECT_NE(r.outcome.err.find("at /run/duration\n  value -1 is out of range"), std::string::npos) << r.outcome.err;
}

TEST(CaseErrors, NoDidYouMeanForANameThatIsNotClose) {
  // "rong" is 2 edits from "none": below the threshold (1 edit for a 4-letter word), no guess.
  json c = small_case();
  c["contact"] = {{"type", "rong"}};
  expect_refused(run_case(c),
                 "config error: case.json at /contact/type\n"
                 "  unknown contact model \"rong\"\n"
                 "  available: hertz_mindlin, linear_spring_dashpot, none\n");
}

TEST(CaseErrors, DidYouMeanIgnoresCase) {
  json c = small_case();
  c["sources"][0]["type"] = "Lattice";
  const auto r = run_case(c);
  EXPECT_EQ(r.outcome.exit_code, 2);
  EXPECT_NE(r.outcome.err.find("unknown particle source \"Lattice\"\n  did you mean \"lattice\"?"), std::string::npos)
      << r.outcome.err;
}

TEST(CaseErrors, InvalidJsonNamesLineAndColumn) {
  TempDir dir("errors");
  std::ofstream(dir.path() / "case.json") << "{\n  \"run\": {\"duration\": 1,}\n}\n";
  const auto o = run_shell(cli() + " run case.json", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("config error: case.json at /\n  not valid JSON at line 2, column 25"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir.path() / "case_output"));
}

TEST(CaseErrors, AFluidSolverWithoutAGrid) {
  json c = small_case();
  c["fluid"] = {{"type", "darcy_compressible"}};
  expect_refused(run_case(c),
                 "config error: case.json at /grid\n"
                 "  the fluid solver needs a grid, and the case sets none\n"
                 "  add /grid with cell_size, bottom and top (see docs/cases.md)\n");
}

TEST(CaseErrors, AGridBoundOnAPlateThatDoesNotExist) {
  json c = small_case();
  c["domain"] = {{"lower", {0, 0, 0}}, {"upper", {0.002, 0.002, 0.002}}, {"periodic", {true, true, false}}};
  c["fluid"] = {{"type", "darcy_compressible"}};
  c["grid"] = {{"cell_size", 0.001}, {"bottom", {{"plate", "floor"}}}, {"top", {{"z", 0.002}}}};
  expect_refused(run_case(c),
                 "config error: case.json at /grid/bottom/plate\n"
                 "  there is no plate named 'floor'\n"
                 "  the case has no plates: give a height with \"z\" instead\n");
}

json fluid_case() {
  json c = small_case();
  c["domain"] = {{"lower", {0, 0, 0}}, {"upper", {0.002, 0.002, 0.002}}, {"periodic", {true, true, false}}};
  c["grid"] = {{"cell_size", 0.001}, {"bottom", {{"z", 0}}}, {"top", {{"z", 0.002}}}};
  return c;
}

TEST(CaseErrors, ARampWithoutItsRate) {
  json c = fluid_case();
  c["fluid"] = {{"type", "darcy_compressible"}, {"base_pressure", {{"type", "ramp"}}}};
  expect_refused(run_case(c),
                 "config error: case.json at /fluid/base_pressure\n"
                 "  a \"ramp\" needs \"rate\"\n"
                 "  constant: value; ramp: rate (and initial, start); step: before, after, at; table: points [[t, v], ...]\n");
}

TEST(CaseErrors, AStepWithoutItsTime) {
  json c = fluid_case();
  c["fluid"] = {{"type", "darcy_compressible"}, {"base_pressure", {{"type", "step"}, {"before", 0}, {"after", 1000}}}};
  expect_refused(run_case(c),
                 "config error: case.json at /fluid/base_pressure\n"
                 "  a \"step\" needs \"at\"\n"
                 "  constant: value; ramp: rate (and initial, start); step: before, after, at; table: points [[t, v], ...]\n");
}

TEST(CaseErrors, ACellSizeOfTwoNumbers) {
  json c = fluid_case();
  c["fluid"] = {{"type", "darcy_compressible"}};
  c["grid"]["cell_size"] = {0.001, 0.001};
  const Refusal r = run_case(c);
  EXPECT_EQ(r.outcome.exit_code, 2);
  EXPECT_EQ(r.outcome.err.rfind("config error: case.json at /grid/cell_size\n", 0), 0u) << r.outcome.err;
  EXPECT_FALSE(r.output_exists);
}

TEST(CaseErrors, APermeabilityFromNoDragLaw) {
  json c = fluid_case();
  c["fluid"] = {{"type", "darcy_compressible"}, {"permeability", "drag_law"}};
  expect_refused(run_case(c),
                 "config error: case.json at /fluid/permeability\n"
                 "  \"drag_law\" needs a drag law with drag, and /drag gives none\n"
                 "  select a law in /drag (e.g. {\"type\": \"gidaspow\"}) or use \"kozeny_carman\"\n");
}

TEST(CaseErrors, AFluidWriterWithoutAFluid) {
  json c = small_case();
  c["writers"] = {{{"type", "fluid_profiles"}}};
  expect_refused(run_case(c),
                 "config error: case.json at /writers/0\n"
                 "  writer.fluid_profiles needs a fluid, and the case has none\n"
                 "  select a /fluid solver and a /grid\n");
}

}  // namespace
}  // namespace quicksand::test
