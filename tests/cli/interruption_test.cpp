// Runs that are interrupted (SIGINT, SIGTERM, SIGHUP, kill -9), whose console pipe closes, or
// whose disk refuses a write: what they keep, what they report, and that a resumed run has
// exactly the files of an uninterrupted one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "cli_support.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

// A fluid-coupled stack (the fluidized_stack example, shortened) writing every kind of series
// and snapshot there is, with checkpoints: about a second of CPU time.
json every_output_case() {
  json c = json::parse(read_file(QUICKSAND_EXAMPLES_DIR "/fluidized_stack.json"));
  c["run"]["duration"] = 0.05;
  c["run"]["checkpoint"] = {{"every", 0.01}};
  c["run"]["output"]["progress"] = "none";
  c["writers"] = json::parse(R"([
    {"type": "time_series", "every": 0.0005},
    {"type": "fluid_profiles", "every": 0.002},
    {"type": "fluid_monitor", "every": 0.001},
    {"type": "contacts", "every": 0.01},
    {"type": "vtk", "every": 0.005, "contacts": true, "fluid": true}])");
  c["probes"] = json::parse(R"([
    {"type": "coordination", "every": 0.001},
    {"type": "packing_fraction", "every": 0.001, "lower": [0, 0, 0.001], "upper": [0.008, 0.008, 0.01]},
    {"type": "particle_trace", "every": 0.0005, "tags": [1, 100]},
    {"type": "plates", "every": 0.001}])");
  return c;
}

// Every file of a run's folder but its records (resolved.json, run.log, timing.txt, the marker,
// the lock), by relative path.
std::map<std::string, std::string> outputs_of(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(folder)) {
    const std::string name = e.path().lexically_relative(folder).string();
    if (!e.is_regular_file() || name == "resolved.json" || name == "run.log" || name == "timing.txt" ||
        name == ".quicksand-output")
      continue;
    files[name] = read_file(e.path());
  }
  return files;
}

std::string status_of(const fs::path& folder) {
  return json::parse(read_file(folder / "resolved.json"))["provenance"]["status"].get<std::string>();
}

fs::path last_checkpoint(const fs::path& folder) {
  fs::path last;
  for (const auto& e : fs::directory_iterator(folder / "checkpoints"))
    if (e.path().filename().string().rfind("step_", 0) == 0 && e.path() > last) last = e.path();
  return last;
}

// Starts the run in the background (its signals at their defaults: a shell's background job
// would ignore SIGINT, and quicksand keeps an ignored signal ignored, as nohup wants), waits until it has written `checkpoints` checkpoints, sends
// `signal` and reports the run's exit code ("rc=N") -- 128 + N for a death by signal N.
std::string interrupt_after(int checkpoints, const std::string& signal, const std::string& run) {
  return "(env --default-signal=INT,HUP " + run + " & pid=$!; for i in $(seq 3000); do "
               "[ $(ls out/checkpoints 2>/dev/null | wc -l) -ge " + std::to_string(checkpoints) +
         " ] && break; sleep 0.01; done; kill -" + signal + " $pid; wait $pid; echo rc=$?)";
}

TEST(Interruption, KillMinus9BetweenCheckpointsThenRestartInPlaceGivesEveryFileOfAnUninterruptedRun) {
  TempDir dir("interrupt");
  dir.write("case.json", every_output_case());
  ASSERT_EQ(run_shell(cli() + " run case.json --output reference", dir.path()).exit_code, 0);
  // Killed after its second checkpoint: its series hold rows past that checkpoint (flushed
  // partial buffers, maybe a half row), its resolved.json still says running.
  const auto killed = run_shell(interrupt_after(2, "9", cli() + " run case.json --output out"), dir.path());
  ASSERT_THAT(killed.out, HasSubstr("rc=137")) << killed.out << killed.err;
  ASSERT_EQ(status_of(dir.path() / "out"), "running");
  const fs::path from = last_checkpoint(dir.path() / "out");
  const auto resumed = run_shell(cli() + " run case.json --output out --restart " + from.string(), dir.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_EQ(status_of(dir.path() / "out"), "completed");
  // Byte for byte: a restart is bitwise, and each series and collection keeps exactly the rows
  // written before the checkpoint.
  const auto want = outputs_of(dir.path() / "reference"), got = outputs_of(dir.path() / "out");
  EXPECT_GE(want.size(), 30u) << "series, vtk snapshots and collections, checkpoints";
  for (const auto& [name, bytes] : want) {
    ASSERT_TRUE(got.count(name)) << name;
    EXPECT_TRUE(got.at(name) == bytes) << name << " differs from the uninterrupted run's";
  }
  // (a temporary file the kill left, .NAME.tmpPID, was removed by the resumed run)
  for (const auto& [name, bytes] : got) EXPECT_TRUE(want.count(name)) << name << " is not in the uninterrupted run's folder";
  EXPECT_FALSE(fs::exists(dir.path() / "out" / ".quicksand.lock")) << "the lock goes with its run";
}

TEST(Interruption, ARestartIntoAnotherFolderStartsItsSeriesWithTheEarlierRows) {
  TempDir dir("interrupt");
  dir.write("case.json", every_output_case());
  ASSERT_EQ(run_shell(cli() + " run case.json --output reference", dir.path()).exit_code, 0);
  const auto killed = run_shell(interrupt_after(3, "9", cli() + " run case.json --output out"), dir.path());
  ASSERT_THAT(killed.out, HasSubstr("rc=137"));
  const auto resumed = run_shell(
      cli() + " run case.json --output elsewhere --restart " + last_checkpoint(dir.path() / "out").string(), dir.path());
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  for (const char* series : {"time_series.csv", "fluid_profiles.csv", "fluid_audit.csv", "coordination.csv",
                             "particle_trace.csv", "contacts.csv", "plates.csv"})
    EXPECT_EQ(read_file(dir.path() / "elsewhere" / series), read_file(dir.path() / "reference" / series)) << series;
}

class Signals : public ::testing::TestWithParam<const char*> {};

// SIGINT, SIGTERM and SIGHUP end the run at the end of its fluid step: a checkpoint to resume
// from, flushed series, timing.txt, the status "interrupted", exit code 6; resumed, the series
// are the uninterrupted run's.
TEST_P(Signals, EndARunCleanlyWithACheckpointAndItResumesWhole) {
  TempDir dir("signal");
  json c = every_output_case();
  c["writers"].erase(4);  // no vtk: quicker
  dir.write("case.json", c);
  ASSERT_EQ(run_shell(cli() + " run case.json --output reference", dir.path()).exit_code, 0);
  const auto stopped = run_shell(interrupt_after(1, GetParam(), cli() + " run case.json --output out"), dir.path());
  ASSERT_THAT(stopped.out, HasSubstr("rc=6")) << stopped.out << stopped.err;
  const fs::path out = dir.path() / "out";
  EXPECT_EQ(status_of(out), "interrupted");
  const auto record = json::parse(read_file(out / "resolved.json"));
  EXPECT_EQ(record["provenance"]["derived"]["stop_reason"], std::string("signal SIG") + GetParam());
  EXPECT_TRUE(fs::exists(out / "timing.txt"));
  EXPECT_FALSE(fs::exists(out / "checkpoints" / "stage.qsc")) << "an interrupted run is no stage's start";
  // Its last checkpoint is of the step it stopped at (off the every-0.01 s grid as a rule).
  const fs::path last = last_checkpoint(out);
  const auto& derived = record["provenance"]["derived"];
  const long steps = std::lround(derived["end_time_s"].get<double>() / derived["dem_time_step_s"].get<double>());
  char name[32];
  std::snprintf(name, sizeof name, "step_%09ld.qsc", steps);
  EXPECT_EQ(last.filename().string(), name);
  EXPECT_THAT(read_file(out / "run.log"), HasSubstr("resume with: quicksand run case.json --output out --restart"));
  ASSERT_EQ(run_shell(cli() + " run case.json --output out --restart " + last.string(), dir.path()).exit_code, 0);
  for (const char* series : {"time_series.csv", "fluid_audit.csv", "coordination.csv", "particle_trace.csv", "plates.csv"})
    EXPECT_EQ(read_file(out / series), read_file(dir.path() / "reference" / series)) << series;
}

INSTANTIATE_TEST_SUITE_P(Run, Signals, ::testing::Values("INT", "TERM", "HUP"));

}  // namespace
}  // namespace quicksand::test
