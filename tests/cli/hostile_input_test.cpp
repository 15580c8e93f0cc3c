// Hostile input does not crash the program (docs/reliability.md#hostile-input): each input here
// crashed, hung or ran away with memory before; now each is refused within a second or two, with
// the place (a JSON pointer, a line and column, or the file) and what is allowed, and nothing is
// written.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "cli_support.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Runs `command` in `dir`, and checks that it took under `seconds` and made no output folder.
// Alone each refusal here takes 0.05 to 1.5 s; 15 s leaves room for a loaded 2-core machine
// running the suite in parallel (before, several hung or took 20 s and more).
Outcome refused_quickly(const std::string& command, const TempDir& dir, double seconds = 15) {
  const auto start = std::chrono::steady_clock::now();
  const Outcome o = run_shell(command, dir.path());
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(took, seconds) << command;
  EXPECT_FALSE(fs::exists(dir.path() / "case_output")) << "a refused case must write nothing";
  return o;
}

std::string text_file(const TempDir& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir.path() / name, std::ios::binary) << text;
  return name;
}

// The small case with `member` (raw JSON text) as its first key.
std::string small_case_with(const std::string& member) {
  const std::string whole = small_case().dump();
  return "{" + member + "," + whole.substr(1);
}

TEST(HostileInput, DeepNestingUnderADescriptionIsRefusedWithItsPlace) {
  // 1e5 nested arrays: valijson and dump() recurse once per level (a stack overflow before).
  TempDir dir("hostile");
  const std::size_t depth = 100000;
  text_file(dir, "case.json", small_case_with("\"description\": " + std::string(depth, '[') + std::string(depth, ']')));
  const auto o = refused_quickly(cli() + " validate case.json", dir);
  EXPECT_EQ(o.exit_code, 2);
  // The root object and 63 arrays make 64 levels: the 64th '[' would be the 65th level. It stands
  // at column 16 + 64 = 80 ({"description": and a space come first).
  std::string pointer = "/description";
  for (int k = 0; k < 63; ++k) pointer += "/0";
  EXPECT_EQ(o.err, "config error: case.json at " + pointer +
                       "\n  arrays and objects are nested more than 64 deep here (line 1, column 80)\n"
                       "  allowed: at most 64 levels (no Quicksand file needs more than 8)\n");
}

TEST(HostileInput, DuplicateKeyIsRefusedNamingPointerAndKey) {
  TempDir dir("hostile");
  text_file(dir, "case.json", small_case_with("\"description\": \"a\",\n  \"description\": \"b\""));
  const auto o = refused_quickly(cli() + " run case.json", dir);
  EXPECT_EQ(o.exit_code, 2);
  // The second key's closing quote is column 15 of line 2 (two spaces, then "description").
  EXPECT_EQ(o.err,
            "config error: case.json at /description\n"
            "  the key \"description\" is given twice in this object\n"
            "  the second one ends at line 2, column 15\n"
            "  allowed: each key once (JSON parsers differ in which one they keep)\n");
}

TEST(HostileInput, NumberBeyondDoubleRangeIsAConfigErrorWithLineAndColumn) {
  // Before: nlohmann's out_of_range escaped the parse_error handler: "error: ...", exit 5.
  TempDir dir("hostile");
  text_file(dir, "case.json", "{\n  \"run\": {\"duration\": 1e400}\n}\n");
  const auto o = refused_quickly(cli() + " run case.json", dir);
  EXPECT_EQ(o.exit_code, 2);
  // 1e400 starts at column 23 of line 2: two spaces and `"run": {"duration": ` come first.
  EXPECT_EQ(o.err,
            "config error: case.json at /run/duration\n"
            "  the number 1e400 at line 2, column 23 is beyond the range of a double\n"
            "  allowed: a finite number, |x| < 1.8e308\n");
}

TEST(HostileInput, SetValuesGoThroughTheSameReader) {
  TempDir dir("hostile");
  dir.write("case.json", small_case());
  auto o = refused_quickly(cli() + " validate case.json --set /run/duration=-1e400", dir);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err,
            "config error: --set /run/duration=-1e400 at /run/duration\n"
            "  the number -1e400 at line 1, column 1 is beyond the range of a double\n"
            "  allowed: a finite number, |x| < 1.8e308\n");
  o = refused_quickly(cli() + " validate case.json --set '/run/dem={\"skin\": 1, \"skin\": 2}'", dir);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("at /run/dem/skin\n  the key \"skin\" is given twice in this object\n"), std::string::npos) << o.err;
  // Deep nesting from the command line (argv holds 128 kB: 60 000 levels).
  o = refused_quickly(cli() + " validate case.json --set /description=" + std::string(60000, '[') + std::string(60000, ']'), dir);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("arrays and objects are nested more than 64 deep here (line 1, column 65)"), std::string::npos)
      << o.err.substr(0, 400);
}

TEST(HostileInput, HugeSetArrayIndexIsRefusedNotAllocated) {
  // Before: nlohmann grew /sources to 1e8 nulls (1.6 GB) before validation said anything.
  TempDir dir("hostile");
  dir.write("case.json", small_case());
  auto o = refused_quickly(cli() + " run case.json --set /sources/100000000/diameter=1", dir);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err,
            "config error: --set /sources/100000000/diameter=1 at /sources/100000000\n"
            "  no item 100000000 in an array of 1\n"
            "  allowed: an index from 0 to 1 (1 or - appends)\n");
  // Under a key that does not exist yet, only index 0 can start an array.
  o = refused_quickly(cli() + " validate case.json --set /walls/5/normal=[0,0,1]", dir);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("at /walls/5\n  no item 5 in an array of 0\n"), std::string::npos) << o.err;
}

TEST(HostileInput, LongStringInAPatternCheckedFieldIsRefusedBeforeTheRegex) {
  // Before: std::regex recursed once per character and overflowed the stack (SIGSEGV).
  TempDir dir("hostile");
  json c = small_case();
  c["writers"] = json::array({{{"type", "time_series"}, {"file", std::string(100000, 'a')}}});
  dir.write("case.json", c);
  const auto o = refused_quickly(cli() + " run case.json", dir);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err,
            "config error: case.json at /writers/0/file\n"
            "  a string of 100000 characters is too long here\n"
            "  allowed: at most 255 characters matching \"^[A-Za-z0-9_.-]+$\"\n");
}

TEST(HostileInput, EmbeddedNulIsEscapedNotTheEndOfTheMessage) {
  TempDir dir("hostile");
  json c = small_case();
  c["probes"][0]["type"] = std::string("template\0energy", 15);
  dir.write("case.json", c);
  const auto o = refused_quickly(cli() + " validate case.json", dir);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("template\\u0000energy"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find('\0'), std::string::npos);
  // The lines after the value are there too (what() used to end at the NUL).
  EXPECT_NE(o.err.find("available: "), std::string::npos) << o.err;
}

TEST(HostileInput, CaseFileThatNeverEndsOrIsAFolder) {
  TempDir dir("hostile");
  auto o = refused_quickly(cli() + " validate /dev/zero", dir);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err,
            "config error: /dev/zero at /\n  the case file is longer than 64 MiB\n"
            "  allowed: a JSON file of at most 64 MiB (particles belong in a particle file)\n");
  fs::create_directory(dir.path() / "folder.json");
  o = refused_quickly(cli() + " validate folder.json", dir);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err, "config error: folder.json at /\n  this is a folder, not a case file\n");
}

TEST(HostileInput, NegativeAndAbsurdCountsOnTheCommandLine) {
  // boost reads "-1" into an unsigned option as 2^64 - 1: bench then ran forever.
  TempDir dir("hostile");
  dir.write("case.json", small_case());
  auto o = refused_quickly(cli() + " bench case.json --steps -1", dir);
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(o.err, "usage error: --steps -1: expected a whole number from 1 to 1000000000\n  see --help\n");
  o = refused_quickly(cli() + " bench case.json --warmup 1e9", dir);
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(o.err, "usage error: --warmup 1e9: expected a whole number from 0 to 1000000000\n  see --help\n");
  // --jobs -1 started 2^64 - 1 threads; 0 started none.
  o = refused_quickly(cli() + " study study.json --jobs 0", dir);
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(o.err, "usage error: --jobs 0: expected a whole number from 1 to 1024\n  see --help\n");
  o = refused_quickly(cli() + " study study.json --most-cases -3", dir);
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_EQ(o.err, "usage error: --most-cases -3: expected a whole number from 0 to 4294967295\n  see --help\n");
}

TEST(HostileInput, StageMatrixOfAbsurdSizeIsRefused) {
  TempDir dir("hostile");
  dir.write("case.json", small_case());
  json values = json::array();
  for (int k = 0; k < 10; ++k) values.push_back(k);
  json matrix;
  for (const char* key : {"a", "b", "c", "d", "e"}) matrix[key] = values;  // 1e5 combinations
  dir.write("study.json", {{"stages", {{{"name", "s"}, {"case", "case.json"}, {"matrix", matrix}}}}});
  const auto o = refused_quickly(cli() + " study study.json --dry-run", dir);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err,
            "config error: study.json at /stages/0/matrix\n"
            "  the matrix makes more than 10000 cases\n"
            "  allowed: at most 10000 combinations per stage; split the study into stages\n");
  EXPECT_FALSE(fs::exists(dir.path() / "study_output"));
}

// `run` of the fluidized stack with its box's upper corner at `upper` (a JSON array), m.
Outcome stack_with_upper_corner(const TempDir& dir, const std::string& upper) {
  return refused_quickly(cli() + " run " + std::string(QUICKSAND_EXAMPLES_DIR) +
                             "/fluidized_stack.json --output case_output --set /domain/upper=" + upper,
                         dir);
}

TEST(HostileInput, KilometreDomainIsRefusedBeforeTheGridIsMade) {
  // Before: a huge box's cell counts overflowed; deposit_kernels and face_pressures crashed after
  // the output folder was made. The schema now bounds each coordinate by 1e4 m, so a 1e20 m box
  // is refused there; a box inside those bounds can still ask for a grid no memory holds.
  TempDir dir("hostile");
  const auto o = stack_with_upper_corner(dir, "[9000,0.08,0.03]");
  EXPECT_EQ(o.exit_code, 2);
  // 9000 m x 0.08 m x 0.01 m (bottom plate top at 1 mm to the grid top at 11 mm) over 2 mm cells:
  // 4.5e6 x 40 x 5 = 9e8 cells.
  EXPECT_NE(o.err.find("at /grid/cell_size\n"
                       "  the fluid grid would have 9e+08 cells\n"
                       "  allowed: at most 1e+08 cells in all; give a larger cell_size\n"),
            std::string::npos)
      << o.err;
  EXPECT_FALSE(fs::exists(dir.path() / "case_output")) << "refused before the output folder is made";
}

TEST(HostileInput, DomainOf1e20MetresIsRefusedByTheSchema) {
  TempDir dir("hostile");
  const auto o = stack_with_upper_corner(dir, "[1e20,0.008,0.03]");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("/domain/upper/0"), std::string::npos) << o.err;
}

TEST(HostileInput, NonFiniteParticlePositionEndsInARefusalNotAnEndlessNeighbourSearch) {
  // Before: the neighbour list's binning never ended on a NaN position (validate hung). The
  // checkpoints slice may refuse the NaN in the file itself first (file and line): either way
  // the refusal is at /sources.
  TempDir dir("hostile");
  text_file(dir, "spheres.csv", "x,y,z,diameter\nnan,0.001,0.001,0.001\n0.003,0.001,0.001,0.001\n");
  json c = small_case();
  c["sources"] = json::array({{{"type", "csv"}, {"file", "spheres.csv"}, {"material", "glass"}}});
  c["contact"] = {{"type", "hertz_mindlin"}};
  dir.write("case.json", c);
  const auto o = refused_quickly("timeout 20 " + cli() + " run case.json", dir);
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("config error: case.json at /sources"), std::string::npos) << o.err;
}

// A plugin folder holding `bytes` as libquicksand_broken.so, searched through QUICKSAND_PLUGIN_PATH.
Outcome with_broken_plugin(const TempDir& dir, const std::string& bytes) {
  fs::create_directories(dir.path() / "plugins");
  std::ofstream(dir.path() / "plugins" / "libquicksand_broken.so", std::ios::binary) << bytes;
  dir.write("case.json", small_case());
  return refused_quickly("env QUICKSAND_PLUGIN_PATH=plugins " + cli() + " validate case.json", dir);
}

TEST(HostileInput, TruncatedPluginLibraryIsRefusedNotSigbus) {
  // Before: dlopen mapped segments past the end of the file and every command died of SIGBUS.
  TempDir dir("hostile");
  const std::string real = read_file(fs::path(QUICKSAND_BUILD_ROOT) / "lib/quicksand/plugins/libquicksand_io_text.so");
  ASSERT_GT(real.size(), 100000u);
  const auto o = with_broken_plugin(dir, real.substr(0, real.size() / 2));
  EXPECT_EQ(o.exit_code, 4);
  const std::string file = (fs::canonical(dir.path()) / "plugins/libquicksand_broken.so").string();
  EXPECT_EQ(o.err, "plugin error: " + file + " is not a loadable plugin library: its section headers lie outside its " +
                       std::to_string(real.size() / 2) +
                       " bytes (truncated?)\n  rebuild it, or remove it from the plugin folder\n");
}

TEST(HostileInput, NonElfAndTinyPluginFilesAreRefused) {
  TempDir dir("hostile");
  auto o = with_broken_plugin(dir, std::string(100, 'x'));
  EXPECT_EQ(o.exit_code, 4);
  EXPECT_NE(o.err.find("libquicksand_broken.so is not a loadable plugin library: it is not an ELF file\n"), std::string::npos)
      << o.err;
  o = with_broken_plugin(dir, "\x7f" "ELF");
  EXPECT_EQ(o.exit_code, 4);
  EXPECT_NE(o.err.find("is not a loadable plugin library: it is 4 bytes long, shorter than an ELF header\n"), std::string::npos)
      << o.err;
}

}  // namespace
}  // namespace quicksand::test
