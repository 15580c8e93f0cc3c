// The output folder rules: what --overwrite may delete, the folders a run refuses, the lock of a
// live run; and outputs that cannot be written (a file-size limit, a closed console pipe).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "cli_support.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

std::string status_of(const fs::path& folder) {
  return json::parse(read_file(folder / "resolved.json"))["provenance"]["status"].get<std::string>();
}

TEST(OutputFolder, OverwriteDeletesOnlyWhatQuicksandWrote) {
  TempDir dir("folder");
  json c = small_case();
  c["run"]["checkpoint"] = {{"every", 0.0005}};
  c["writers"] = json::parse(R"([{"type": "vtk", "every": 0.0005}])");
  dir.write("case.json", c);
  ASSERT_EQ(run_shell(cli() + " run case.json --output out", dir.path()).exit_code, 0);
  const fs::path out = dir.path() / "out";
  EXPECT_THAT(read_file(out / ".quicksand-output"), HasSubstr("vtk/particles_000000.vtp\n"));
  std::ofstream(out / "notes.txt") << "mine";
  std::ofstream(out / "vtk" / "my_render.png") << "mine";
  // The rerun without checkpoints or vtk: the earlier run's files go, the user's stay.
  const auto o = run_shell(cli() + " run case.json --output out --overwrite --set /writers=[] --set /run/checkpoint={}",
                           dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(read_file(out / "notes.txt"), "mine");
  EXPECT_EQ(read_file(out / "vtk" / "my_render.png"), "mine");
  EXPECT_FALSE(fs::exists(out / "vtk" / "particles_000000.vtp"));
  EXPECT_FALSE(fs::exists(out / "checkpoints")) << "a folder the earlier run made goes when it is left empty";
  EXPECT_FALSE(fs::exists(out / "particles.pvd"));
  EXPECT_TRUE(fs::exists(out / "energy.csv"));
}

TEST(OutputFolder, RefusesTheCurrentDirectoryAndFoldersHoldingTheInputs) {
  TempDir dir("folder");
  fs::create_directories(dir.path() / "cases");
  dir.write("cases/case.json", small_case());
  std::ofstream(dir.path() / "cases" / ".quicksand-output") << "";  // even one that looks like an output
  for (const auto& [output, why] : std::vector<std::pair<std::string, std::string>>{
           {".", "refusing to write a run into the current directory"},
           {"cases", "refusing to write a run into a folder that holds its input"},
           {dir.path().parent_path().string(), "refusing to write a run into a folder that holds its input"},
           {"/", "refusing to write a run into a folder that holds its input"}}) {
    const auto o = run_shell(cli() + " run cases/case.json --overwrite --output " + output, dir.path());
    EXPECT_EQ(o.exit_code, 2) << output;
    EXPECT_THAT(o.err, HasSubstr(why)) << output;
  }
  EXPECT_TRUE(fs::exists(dir.path() / "cases" / "case.json"));
  EXPECT_FALSE(fs::exists(dir.path() / "cases" / "resolved.json"));
  // A folder without the marker (an old one, or someone else's) is not a run's to replace.
  fs::create_directories(dir.path() / "data");
  std::ofstream(dir.path() / "data" / "resolved.json") << "{}";
  const auto o = run_shell(cli() + " run cases/case.json --overwrite --output data", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("not a quicksand output folder (it has no .quicksand-output)"));
}

// A folder a live run holds (its lock names a live pid: here this test's own) is refused; a lock
// whose process is gone, or that another host took, is taken over with a warning.
TEST(OutputFolder, ALiveRunsLockIsRespectedAndAStaleOneTakenOver) {
  TempDir dir("folder");
  dir.write("case.json", small_case());
  ASSERT_EQ(run_shell(cli() + " run case.json --output out", dir.path()).exit_code, 0);
  std::ofstream(dir.path() / "out" / ".quicksand.lock") << ::getpid() << "\n";
  auto o = run_shell(cli() + " run case.json --output out --overwrite", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, HasSubstr("a live run (pid " + std::to_string(::getpid()) + ") is writing this folder"));
  EXPECT_EQ(status_of(dir.path() / "out"), "completed") << "nothing was touched";
  const auto gone = run_shell("sh -c 'echo $$'", dir.path());  // a pid that has exited
  std::ofstream(dir.path() / "out" / ".quicksand.lock") << gone.out;
  o = run_shell(cli() + " run case.json --output out --overwrite", dir.path());
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.err, HasSubstr("taking over the lock of a run that is gone"));
  EXPECT_FALSE(fs::exists(dir.path() / "out" / ".quicksand.lock"));
  // A lock another host took (a batch job on another node of a shared file system, killed): its
  // pid, though alive here, is not that run's; it is taken over.
  std::ofstream(dir.path() / "out" / ".quicksand.lock") << ::getpid() << "\nanother-node-of-the-cluster\n";
  o = run_shell(cli() + " run case.json --output out --overwrite", dir.path());
  EXPECT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(o.err, HasSubstr("taking over the lock of a run that is gone"));
}

// A write the file system refuses (here a file-size limit, EFBIG, as a full disk's ENOSPC) ends
// the run "failed" with the file named and exit code 5, never "completed".
TEST(OutputFolder, AWriteTheFileSystemRefusesFailsTheRun) {
  TempDir dir("folder");
  json c = small_case();
  c["run"]["duration"] = 0.01;
  c["writers"] = json::parse(R"([{"type": "time_series", "every": 0}])");  // 3711 rows of ~130 bytes: past 16 kB soon
  dir.write("case.json", c);
  const auto o = run_shell("ulimit -f 16; " + cli() + " run case.json --output out", dir.path());
  EXPECT_EQ(o.exit_code, 5) << o.err;
  EXPECT_THAT(o.err, HasSubstr("an output could not be written: cannot write"));
  EXPECT_THAT(o.err, HasSubstr("time_series.csv"));
  EXPECT_EQ(status_of(dir.path() / "out"), "failed");
}

// A console pipe that closes (quicksand run ... | head) quiets the output; the run goes on.
TEST(OutputFolder, AClosedConsolePipeDoesNotEndTheRun) {
  TempDir dir("folder");
  json c = small_case();
  c["run"]["duration"] = 0.05;
  c["run"]["output"]["progress"] = "log";
  c["run"]["output"]["log_every"] = 1e-6;
  dir.write("case.json", c);
  const auto o = run_shell("(" + cli() + " run case.json --output out 2>&1; echo $? > rc.txt) | head -c 20", dir.path());
  EXPECT_EQ(o.out.size(), 20u);
  EXPECT_EQ(read_file(dir.path() / "rc.txt"), "0\n");
  EXPECT_EQ(status_of(dir.path() / "out"), "completed");
}

// A second SIGINT ends the process at once (here during the packing of a large random bed,
// seconds of work): the first asked for a clean end, the second takes SIGINT's default action.
TEST(OutputFolder, ASecondSignalEndsTheProcessAtOnce) {
  TempDir dir("folder");
  const std::string slow = cli() + " run " QUICKSAND_EXAMPLES_DIR "/deposition_10k.json --output out"
                           " --set /sources/0/count=200000 --set /sources/0/upper=[0.11,0.11,0.36]";
  const auto o = run_shell("(env --default-signal=INT " + slow + " 2>/dev/null & pid=$!; sleep 0.5; kill -INT $pid; sleep 0.2; "
                           "kill -INT $pid; wait $pid; echo rc=$?)", dir.path());
  EXPECT_THAT(o.out, HasSubstr("rc=130")) << "128 + SIGINT: killed by the signal";
  EXPECT_FALSE(fs::exists(dir.path() / "out")) << "it was still preparing: nothing written";
}

// A study's case ignores a repeat sent by its driver (QUICKSAND_STUDY_DRIVER): a dying driver
// sends its death signal once per thread, and the repeat must not cut the case's clean end short.
// Here the shell plays the driver: its two SIGINTs end the run cleanly (6), not by SIGINT (130).
// (100 000 spheres: a second or two of packing, which then succeeds; 200 000 would not fit.)
TEST(OutputFolder, ARepeatFromTheStudyDriverIsNotASecondSignal) {
  TempDir dir("folder");
  const std::string slow = cli() + " run " QUICKSAND_EXAMPLES_DIR "/deposition_10k.json --output out"
                           " --set /sources/0/count=100000 --set /sources/0/upper=[0.11,0.11,0.36]";
  const auto o = run_shell("sh -c 'QUICKSAND_STUDY_DRIVER=$$ env --default-signal=INT " + slow +
                               " 2>/dev/null & pid=$!; sleep 0.5; kill -INT $pid; sleep 0.2; kill -INT $pid; wait $pid; echo rc=$?'",
                           dir.path());
  EXPECT_THAT(o.out, HasSubstr("rc=6")) << "the clean end of an interrupted run";
  EXPECT_FALSE(fs::exists(dir.path() / "out")) << "it was still preparing: nothing written";
}

}  // namespace
}  // namespace quicksand::test
