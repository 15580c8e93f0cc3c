// A stage run (`--from CHECKPOINT --reset ...`) records its start under /run/start of
// resolved.json: the checkpoint's absolute path, its FNV-1a 64 content hash and the resets. Running
// that resolved.json repeats the stage byte for byte; a checkpoint whose content changed since is
// refused before the run (exit 2); a --from on the command line replaces the recorded start.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// FNV-1a 64 of a whole file, written out here independently of the code under test.
std::string fnv1a_64(const fs::path& file) {
  std::uint64_t h = 14695981039346656037ull;
  for (const unsigned char c : read_file(file)) h = (h ^ c) * 1099511628211ull;
  std::ostringstream text;
  text << std::hex << std::setw(16) << std::setfill('0') << h;
  return text.str();
}

// The files of an output folder that a repeat must reproduce: everything but the record of the
// run itself (resolved.json's provenance, run.log's times, timing.txt).
std::vector<fs::path> reproducible_files(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(folder)) {
    const auto name = e.path().filename().string();
    if (e.is_regular_file() && name != "resolved.json" && name != "run.log" && name != "timing.txt")
      files.push_back(fs::relative(e.path(), folder));
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Stage one consolidates the stack under 10 kPa and writes its stage checkpoint; stage two (no
// sources) shears it at 1 mm/s from that checkpoint, its shear and rotation reset.
struct TwoStages {
  TempDir dir{"staged"};
  fs::path stage;  // stage one's checkpoints/stage.qsc
  TwoStages() {
    json one = stack_case(0.002, json::array({servo({{"type", "constant"}, {"value", 10000}})}));
    one["run"]["checkpoint"] = {{"stage_at_end", true}};
    stage = run_case(dir, "one", one) / "checkpoints" / "stage.qsc";
    json two = stack_case(0.0005, {servo({{"type", "constant"}, {"value", 10000}}),
                                   {{"type", "shear_velocity"}, {"plate", "top"}, {"velocity", {{"type", "constant"}, {"value", 0.001}}}}});
    two.erase("sources");
    two["run"]["checkpoint"] = {{"at_end", true}};
    dir.write("two.json", two);
  }
  Outcome run(const std::string& args) const { return run_shell(cli() + " " + args, dir.path()); }
  json resolved(const std::string& folder) const { return json::parse(read_file(dir.path() / folder / "resolved.json")); }
};

TEST(StagedReproduction, ResolvedJsonRecordsTheStartAndRepeatsTheStageByteForByte) {
  const TwoStages s;
  const auto two = s.run("run two.json --output two --from " + s.stage.string() + " --reset shear --reset rotation");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const json start = s.resolved("two")["run"]["start"];
  EXPECT_EQ(start, json({{"checkpoint", s.stage.lexically_normal().string()},
                         {"fnv1a_64", fnv1a_64(s.stage)},
                         {"reset", {"shear", "rotation"}}}));
  // Before, this failed with "no particle lies in the plate's region": the case has no sources.
  const auto again = s.run("run two/resolved.json --output again");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const auto files = reproducible_files(s.dir.path() / "two");
  EXPECT_EQ(files, reproducible_files(s.dir.path() / "again"));
  EXPECT_GT(files.size(), 2u) << "shear.csv and the end checkpoint at least";
  for (const auto& f : files)
    EXPECT_TRUE(read_file(s.dir.path() / "two" / f) == read_file(s.dir.path() / "again" / f)) << f << " differs";
  json a = s.resolved("two"), b = s.resolved("again");
  a.erase("provenance"), b.erase("provenance");
  EXPECT_EQ(a, b) << "the repeat records the same resolved case, its start included";
  // A case without a start records none.
  EXPECT_FALSE(s.resolved("one")["run"].contains("start"));
}

TEST(StagedReproduction, ACheckpointThatChangedSinceIsRefusedBeforeTheRun) {
  const TwoStages s;
  const fs::path copy = s.dir.path() / "copy.qsc";
  fs::copy_file(s.stage, copy);
  ASSERT_EQ(s.run("run two.json --output two --from copy.qsc --reset shear").exit_code, 0);
  const std::string recorded = fnv1a_64(copy);
  std::ofstream(copy, std::ios::binary | std::ios::app) << "x";  // the file is no longer the one it started from
  const std::string actual = fnv1a_64(copy);
  const std::string refusal = "config error: two/resolved.json at /run/start/fnv1a_64\n"
                              "  the checkpoint " + copy.string() + " is not the file this case started from\n"
                              "  recorded FNV-1a 64 hash " + recorded + ", its content now hashes to " + actual + "\n"
                              "  restore that file, or remove /run/start/fnv1a_64 to start from the file as it is now\n";
  for (const std::string command : {"run two/resolved.json --output again", "validate two/resolved.json"}) {
    const auto o = s.run(command);
    EXPECT_EQ(o.exit_code, 2) << command;
    EXPECT_EQ(o.err, refusal) << command;
  }
  EXPECT_FALSE(fs::exists(s.dir.path() / "again"));
  // A missing checkpoint is named too.
  fs::remove(copy);
  const auto missing = s.run("run two/resolved.json --output again");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_EQ(missing.err, "config error: two/resolved.json at /run/start/checkpoint\n"
                         "  cannot open the checkpoint\n"
                         "  the checkpoint: " + copy.string() + "\n");
}

TEST(StagedReproduction, TheCommandLinesFromReplacesTheRecordedStartWithAWarning) {
  const TwoStages s;
  // A start written by hand: relative to the case file, no hash (it is not checked).
  json case_with_start = json::parse(read_file(s.dir.path() / "two.json"));
  case_with_start["run"]["start"] = {{"checkpoint", "one/checkpoints/stage.qsc"}, {"reset", {"rotation"}}};
  s.dir.write("three.json", case_with_start);
  const auto three = s.run("run three.json --output three");
  ASSERT_EQ(three.exit_code, 0) << three.err;
  EXPECT_EQ(s.resolved("three")["run"]["start"]["checkpoint"], s.stage.lexically_normal().string());
  EXPECT_EQ(s.resolved("three")["run"]["start"]["fnv1a_64"], fnv1a_64(s.stage));
  // The command line wins, its resets with it.
  const fs::path other = s.dir.path() / "other.qsc";
  fs::copy_file(s.stage, other);  // the same bytes in another file
  const auto four = s.run("run three/resolved.json --output four --from other.qsc --reset shear");
  ASSERT_EQ(four.exit_code, 0) << four.err;
  EXPECT_NE(four.err.find("[warning] --from other.qsc (resets: shear) replaces the start three/resolved.json records "
                          "at /run/start (" + s.stage.lexically_normal().string() + ", resets: rotation)"),
            std::string::npos)
      << four.err;
  EXPECT_EQ(s.resolved("four")["run"]["start"],
            json({{"checkpoint", other.string()}, {"fnv1a_64", fnv1a_64(s.stage)}, {"reset", {"shear"}}}));
}

}  // namespace
}  // namespace quicksand::test
