// `quicksand study`: a three-stage study of tiny cases (a plate sliding on a frozen stack of
// spheres): a consolidation, a calibration over a 2-value sigma_n matrix fitted by Mohr-Coulomb, and a hold
// whose shear stress refers to the fit. Partial runs resume, interrupted cases continue from
// their checkpoints, and at most `jobs` cases run at once.
#include <gmock/gmock.h>
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sched.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "cli_support.hpp"
#include "study_cases.hpp"
#include "quicksand/loop/checkpoint.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A file's FNV-1a 64 hash as resolved.json's /run/start records it (16 lowercase hex digits).
std::string hex_hash(const std::string& bytes) {
  std::ostringstream text;
  text << std::hex << std::setw(16) << std::setfill('0') << fingerprint(bytes);
  return text.str();
}

// The cases of a stage share the cores: each gets OMP_NUM_THREADS = max(1, cores / cases at
// once) (docs/parallel.md), or --threads; study.log says which, and each case's resolved.json
// records the threads it used.
TEST(Study, CasesShareTheCoresOrTakeTheThreadsTheyAreGiven) {
  TempDir dir("study");
  write_cases(dir);
  const fs::path out = dir.path() / "study_output";
  auto used = [&](const std::string& folder) {
    const auto r = json::parse(read_file(out / folder / "resolved.json"))["provenance"]["derived"]["threads"];
    return std::make_pair(r["used"].get<int>(), r["from"].get<std::string>());
  };
  // --threads 3 (more than this machine's cores: told otherwise), one case only.
  auto o = run_shell("env -u OMP_NUM_THREADS " + cli() + " study study.json --most-cases 1 --threads 3", dir.path());
  EXPECT_EQ(used("consolidate/case"), std::make_pair(3, std::string("OMP_NUM_THREADS")));
  EXPECT_EQ(count(log_lines(out / "study.log"), "# stage consolidate: 1 case(s) at once, 3 thread(s) each"), 1);
  // By default: the two calibrations run side by side (jobs 2) and split the cores.
  cpu_set_t mask;
  CPU_ZERO(&mask);
  ASSERT_EQ(sched_getaffinity(0, sizeof mask, &mask), 0);
  const int each = std::max(1, CPU_COUNT(&mask) / 2);
  o = run_shell("env -u OMP_NUM_THREADS " + cli() + " study study.json --most-cases 2", dir.path());
  EXPECT_EQ(count(log_lines(out / "study.log"), fmt::format("# stage calibrate: 2 case(s) at once, {} thread(s) each", each)), 1);
  for (const auto& e : fs::directory_iterator(out / "calibrate")) {
    if (!fs::exists(e.path() / "resolved.json")) continue;
    EXPECT_EQ(used("calibrate/" + e.path().filename().string()), std::make_pair(each, std::string("OMP_NUM_THREADS")));
  }
  // The driver's own OMP_NUM_THREADS is passed on untouched.
  o = run_shell("OMP_NUM_THREADS=1 " + cli() + " study study.json --most-cases 1", dir.path());
  EXPECT_EQ(count(log_lines(out / "study.log"), "OMP_NUM_THREADS as set"), 1);
}

TEST(Study, RunsResumesAndFitsMohrCoulomb) {
  TempDir dir("study");
  write_cases(dir);
  const fs::path out = dir.path() / "study_output";
  // A partial run: one case, then stop (as if killed after it).
  auto o = run_shell(cli() + " study study.json --most-cases 1", dir.path());
  EXPECT_NE(o.exit_code, 0) << "the study is not complete yet";
  EXPECT_EQ(count(log_lines(out / "study.log"), " start "), 1);
  // The rerun skips the finished case and runs the rest.
  o = run_shell(cli() + " study study.json", dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.out << o.err;
  auto lines = log_lines(out / "study.log");
  EXPECT_EQ(count(lines, "skip consolidate/case"), 1);
  EXPECT_EQ(count(lines, " start "), 7);  // 1 + 2 calibrations + 2 x 2 holds
  for (const auto& l : lines) EXPECT_EQ(l.find("running=3"), std::string::npos) << "more than jobs = 2 at once: " << l;
  EXPECT_GT(count(lines, "running=2"), 0) << "the two cases of a stage ran side by side";
  // The fit goes through both steady states (two points: exactly, R^2 = 1). The plate rides over
  // a layer of spheres with mu_p = 0.5, so tau/sigma_n is of that order (measured 0.46).
  const auto fit = json::parse(read_file(out / "calibrate" / "mohr_coulomb.json"));
  const double mu = fit["mu_mc"].get<double>(), c = fit["cohesion_Pa"].get<double>();
  ASSERT_EQ(fit["cases"].size(), 2u);
  for (const auto& k : fit["cases"]) {
    const double sigma = k["sigma_n_Pa"].get<double>(), tau = k["tau_ss_Pa"].get<double>();
    EXPECT_NEAR(c + mu * sigma, tau, 1e-6 * tau);
    EXPECT_GT(tau / sigma, 0.3);
    EXPECT_LT(tau / sigma, 0.6);
  }
  EXPECT_NEAR(fit["r2"].get<double>(), 1.0, 1e-9);
  // Each hold's shear stress came from the fit: tau / tau_ss(sigma_n) is its matrix ratio, and it
  // started from the calibration at its own sigma_n (the key they share).
  const Csv summary(out / "summary.csv");
  const auto ratio = summary.column("tau_over_tau_ss"), wanted = summary.column("ratio");
  const auto sigma = summary.column("sigma_n");
  ASSERT_EQ(ratio.size(), 7u);
  for (std::size_t row = 3; row < 7; ++row) EXPECT_NEAR(ratio[row], wanted[row], 1e-4) << "row " << row;
  for (const auto& [name, sigma_n] : {std::pair{"ratio-0.5_sigma_n-5000", "5000"}, {"ratio-0.8_sigma_n-10000", "10000"}}) {
    const auto held = json::parse(read_file(out / "hold" / name / "resolved.json"));
    const std::string from = std::string("calibrate/sigma_n-") + sigma_n + "/checkpoints/stage.qsc";
    EXPECT_NE(held["provenance"]["command_line"].get<std::string>().find(from), std::string::npos) << name;
    // Its resolved.json records that start, so that running it repeats the case.
    const json& start = held["run"]["start"];
    EXPECT_EQ(start["checkpoint"], (out / from).lexically_normal().string()) << name;
    EXPECT_EQ(start["reset"], json::array({"shear"})) << name;
    EXPECT_EQ(start["fnv1a_64"], hex_hash(read_file(out / from))) << name;
  }
  EXPECT_NEAR(sigma[3], 5000, 0) << "the matrix value in its column";
  // An interrupted case (its record says "running", as a killed run leaves it, and only its first
  // checkpoint written) resumes from that checkpoint in its own folder; the others are skipped.
  // The folder holds the whole series, the rows before the checkpoint kept and the resumed ones
  // after them, equal to the uninterrupted run's byte for byte (a bitwise restart, the probe's
  // references and onset detectors carried in the checkpoint), and the same failure.json.
  const fs::path held = out / "hold" / "ratio-0.8_sigma_n-10000";
  const std::string whole_series = read_file(held / "shear.csv"), whole_failure = read_file(held / "failure.json");
  std::vector<fs::path> checkpoints;
  for (const auto& e : fs::directory_iterator(held / "checkpoints"))
    if (e.path().filename().string().rfind("step_", 0) == 0) checkpoints.push_back(e.path());
  std::sort(checkpoints.begin(), checkpoints.end());
  ASSERT_GE(checkpoints.size(), 3u);
  for (std::size_t k = 1; k < checkpoints.size(); ++k) fs::remove(checkpoints[k]);
  auto record = json::parse(read_file(held / "resolved.json"));
  record["provenance"]["status"] = "running";
  std::ofstream(held / "resolved.json") << record.dump();
  o = run_shell(cli() + " study study.json", dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.out << o.err;
  lines = log_lines(out / "study.log");
  EXPECT_EQ(count(lines, "resume hold/ratio-0.8_sigma_n-10000"), 1);
  EXPECT_FALSE(fs::exists(out / "hold" / "ratio-0.8_sigma_n-10000.interrupted")) << "resumed in place";
  EXPECT_EQ(json::parse(read_file(held / "resolved.json"))["provenance"]["status"], "completed");
  EXPECT_NE(read_file(held / "resolved.json").find("--restart"), std::string::npos);
  EXPECT_EQ(read_file(held / "shear.csv"), whole_series);
  EXPECT_EQ(read_file(held / "failure.json"), whole_failure);
  // Interrupted again: once after its first checkpoint with a row cut in half at the end of its
  // series (as kill -9 mid-write leaves it: the resumed run drops the rows after the checkpoint),
  // once before it wrote any (it runs again from its start). The series stays whole both times.
  auto interrupt = [&](bool keep_first_checkpoint) {
    std::vector<fs::path> own;
    for (const auto& e : fs::directory_iterator(held / "checkpoints"))
      if (e.path().filename().string().rfind("step_", 0) == 0) own.push_back(e.path());
    std::sort(own.begin(), own.end());
    for (std::size_t k = keep_first_checkpoint ? 1 : 0; k < own.size(); ++k) fs::remove(own[k]);
    if (keep_first_checkpoint) std::ofstream(held / "shear.csv", std::ios::app) << "1.0e+00,123";
    auto r = json::parse(read_file(held / "resolved.json"));
    r["provenance"]["status"] = "running";
    std::ofstream(held / "resolved.json") << r.dump();
  };
  for (const bool keep_first : {true, false}) {
    interrupt(keep_first);
    o = run_shell(cli() + " study study.json", dir.path());
    ASSERT_EQ(o.exit_code, 0) << o.out << o.err;
    EXPECT_EQ(read_file(held / "shear.csv"), whole_series) << (keep_first ? "from its own checkpoint" : "from the earlier one");
    EXPECT_EQ(read_file(held / "failure.json"), whole_failure);
  }
  EXPECT_EQ(count(log_lines(out / "study.log"), "resume hold/ratio-0.8_sigma_n-10000"), 2);
  EXPECT_EQ(count(log_lines(out / "study.log"), "start hold/ratio-0.8_sigma_n-10000"), 2) << "first, and without checkpoints";
}

// apps/plot/plot_study.py draws the calibration, the onsets against the fit and the friction
// histories from a study's output (skipped where Debian's python3-matplotlib is missing).
// --ranks 2: every case over two MPI ranks (oversubscribed here), the same summary as one process
// per case to round-off. Skipped where the build has no MPI or mpirun is missing.
TEST(Study, RunsEachCaseOverRanksWithTheSameSummary) {
  TempDir dir("study");
  if (run_shell(cli() + " --version", dir.path()).out.find("MPI domain decomposition: on") == std::string::npos ||
      run_shell("command -v mpirun", dir.path()).exit_code != 0 ||
      run_shell("OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 true", dir.path())
              .exit_code != 0)
    GTEST_SKIP() << "needs an MPI build and an mpirun that can start two processes (libopenmpi-dev, openmpi-bin)";
  write_cases(dir);
  ASSERT_EQ(run_shell(cli() + " study study.json", dir.path()).exit_code, 0);
  fs::rename(dir.path() / "study_output", dir.path() / "one_process");
  const auto o = run_shell("QUICKSAND_MPIRUN='env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
                           "OMPI_MCA_mpi_yield_when_idle=1 OMPI_MCA_btl_vader_single_copy_mechanism=none mpirun --oversubscribe -np' " + cli() +
                               " study study.json --ranks 2 --threads 1 --jobs 1",  // one mpirun at a time
                           dir.path());
  const fs::path out = dir.path() / "study_output";
  if (o.exit_code != 0) FAIL() << o.out << o.err << study_logs(out);  // what the cases said
  EXPECT_EQ(count(log_lines(out / "study.log"), ", 2 MPI rank(s) each"), 3);  // one note per stage
  EXPECT_NE(read_file(out / "consolidate/case/run.log").find("ranks: 2 as 2 x 1 x 1 bricks"), std::string::npos);
  // The summaries: the same cases, columns and values to round-off.
  expect_same_summaries(dir.path() / "one_process/summary.csv", out / "summary.csv", 1e-6);
}

TEST(Study, PlotsItsOutput) {
  TempDir dir("study");  // (run_shell keeps its output in the folder: never the shared build folder)
  if (run_shell("/usr/bin/python3 -c 'import matplotlib'", dir.path()).exit_code != 0)
    GTEST_SKIP() << "python3-matplotlib is not installed (scripts/test.sh installs it)";
  write_cases(dir);
  ASSERT_EQ(run_shell(cli() + " study study.json", dir.path()).exit_code, 0);
  const auto o = run_shell("/usr/bin/python3 " QUICKSAND_SOURCE_DIR "/apps/plot/plot_study.py study_output", dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.out << o.err;
  for (const char* name : {"mohr_coulomb.png", "onsets.png", "friction.png"}) {
    const std::string png = read_file(dir.path() / "study_output" / "plots" / name);
    EXPECT_GT(png.size(), 10000u) << name;
    EXPECT_EQ(png.substr(1, 3), "PNG") << name;
  }
}

// Ctrl-C reaches the running case (std::system ignores it in the study itself): the study then
// starts no other case, and the rerun resumes.
TEST(Study, StopsStartingCasesAfterCtrlC) {
  TempDir dir("study");
  write_cases(dir);
  dir.write("long.json", stack(2.0, json::array({servo(10000)}), true));  // seconds of wall time
  dir.write("study.json", json{{"stages", {{{"name", "long"}, {"case", "long.json"}, {"matrix", {{"k", {1, 2}}}}}}}});
  // The study runs in its own session with SIGINT at its default, as a terminal's foreground job;
  // its process group gets SIGINT, as Ctrl-C sends it, once the first case runs.
  const std::string driver = R"(
import os, signal, subprocess, sys, time
study = subprocess.Popen(sys.argv[1:], stdout=open("study.out", "w"), stderr=subprocess.STDOUT,
                         start_new_session=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
for _ in range(400):
    if os.path.exists("study_output/study.log") and " start " in open("study_output/study.log").read():
        break
    time.sleep(0.025)
time.sleep(0.3)
os.killpg(study.pid, signal.SIGINT)
print("exit=%d" % study.wait())
)";
  std::ofstream(dir.path() / "ctrl_c.py") << driver;
  const auto o = run_shell("python3 ctrl_c.py " + cli() + " study study.json", dir.path());
  EXPECT_EQ(o.out.find("exit=0"), std::string::npos) << o.out << read_file(dir.path() / "study.out");
  const auto lines = log_lines(dir.path() / "study_output" / "study.log");
  EXPECT_EQ(count(lines, " start "), 1) << "no case starts after the interrupted one";
  EXPECT_EQ(count(lines, "interrupted long/k-1"), 1);
  EXPECT_FALSE(fs::exists(dir.path() / "study_output" / "long" / "k-2"));
}

// The driver killed (kill -9, which it cannot catch) or sent a signal alone (not its process
// group): its running case ends cleanly as interrupted, with a checkpoint, and no quicksand run is
// left behind. (The case gets SIGTERM from PR_SET_PDEATHSIG, or the signal passed on.)
class StudyDriver : public ::testing::TestWithParam<const char*> {};

TEST_P(StudyDriver, LeavesNoOrphanedCaseWhenItIsKilledOrSignalled) {
  TempDir dir("study");
  json long_case = stack(2.0, json::array({servo(10000)}), true);  // seconds of wall time
  long_case["run"]["checkpoint"] = {{"every", 0.05}};
  dir.write("long.json", long_case);
  dir.write("study.json", json{{"stages", {{{"name", "long"}, {"case", "long.json"}}}}});
  const std::string script = std::string("(") + cli() + " study study.json > study.out 2>&1 & pid=$!; " +
                             "for i in $(seq 1000); do [ -e study_output/long/case/.quicksand.lock ] && break; sleep 0.01; done; " +
                             "sleep 0.3; kill -" + GetParam() + " $pid; wait $pid; echo driver=$?; " +
                             "for i in $(seq 1000); do [ -e study_output/long/case/.quicksand.lock ] || break; sleep 0.01; done; "
                             "[ -e study_output/long/case/.quicksand.lock ] && echo orphan; true)";
  const auto o = run_shell(script, dir.path());
  EXPECT_THAT(o.out, ::testing::HasSubstr(std::string("driver=") + (std::string(GetParam()) == "9" ? "137" : "6")))
      << o.out << read_file(dir.path() / "study.out");
  // An orphan would still hold its lock and its record would still say "running".
  EXPECT_EQ(o.out.find("orphan"), std::string::npos) << "a case outlived its study";
  const fs::path c = dir.path() / "study_output" / "long" / "case";
  const auto record = json::parse(read_file(c / "resolved.json"));
  EXPECT_EQ(record["provenance"]["status"], "interrupted") << read_file(c.string() + ".log");
  EXPECT_EQ(record["provenance"]["derived"]["stop_reason"], "signal SIGTERM");
  EXPECT_TRUE(fs::exists(c / "checkpoints")) << "it ended with a checkpoint to resume from";
}

INSTANTIATE_TEST_SUITE_P(Study, StudyDriver, ::testing::Values("9", "TERM"));

TEST(Study, RefusesAnUnknownStageReference) {
  TempDir dir("study");
  write_cases(dir);
  json s = study_file();
  s["stages"][1]["from"] = "stage:consolidation";
  dir.write("study.json", s);
  const auto o = run_shell(cli() + " study study.json", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("no earlier stage named 'consolidation'"), std::string::npos) << o.err;
}

// Eight spheres on a lattice, run briefly; the particles written as LAMMPS data at the end.
json spheres(bool with_sources) {
  json c = {{"run", {{"duration", 2e-5}, {"gravity", {0, 0, 0}}, {"output", {{"progress", "none"}}}}},
            {"domain", {{"lower", {0, 0, 0}}, {"upper", {0.004, 0.004, 0.004}}, {"periodic", {true, true, false}}}},
            {"materials", {{"glass", {{"density", 2500}, {"youngs_modulus", 1e8}, {"poisson_ratio", 0.23}}}}},
            {"contact", {{"type", "hertz_mindlin"}}},
            {"writers", {{{"type", "lammps_data"}, {"every", 1.0}}}}};
  if (with_sources)
    c["sources"] = {{{"type", "lattice"}, {"material", "glass"}, {"diameter", 1e-3}, {"counts", {2, 2, 2}}, {"spacing", 2e-3}}};
  return c;
}

TEST(Study, PicksTheCaseItStartsFromAndPassesStageFolders) {
  TempDir dir("study");
  dir.write("make.json", spheres(true));
  dir.write("continue.json", spheres(false));
  json reread = spheres(false);
  reread["sources"] = {{{"type", "lammps_data"}, {"file", "none.data"}, {"material", "glass"}}};
  dir.write("reread.json", reread);
  json s = {{"stages",
             {{{"name", "make"}, {"case", "make.json"}, {"matrix", {{"k", {1, 2}}}}},
              {{"name", "continue"}, {"case", "continue.json"}, {"from", {{"stage", "make"}, {"where", {{"k", 2}}}}}},
              {{"name", "reread"}, {"case", "reread.json"}, {"matrix", {{"k", {1}}}},
               {"set", {{"/sources/0/file", "${stage:make}/particles.data"}}}}}}};
  dir.write("study.json", s);
  auto o = run_shell(cli() + " study study.json", dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.out << o.err;
  const fs::path out = dir.path() / "study_output";
  const auto continued = json::parse(read_file(out / "continue" / "case" / "resolved.json"));
  EXPECT_NE(continued["provenance"]["command_line"].get<std::string>().find("make/k-2/checkpoints/stage.qsc"), std::string::npos)
      << "where picks k = 2";
  const auto reread_record = json::parse(read_file(out / "reread" / "k-1" / "resolved.json"));
  EXPECT_EQ(reread_record["sources"][0]["file"].get<std::string>(), (out / "make" / "k-1" / "particles.data").string())
      << "${stage:make} is the folder of make's case with the same k";
  EXPECT_EQ(reread_record["provenance"]["derived"]["particles"].get<int>(), 8);
  // Without `where`, "stage:make" is ambiguous for a case that has no k: refused before anything runs.
  s["stages"][1]["from"] = "stage:make";
  dir.write("study.json", s);
  o = run_shell(cli() + " study study.json", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("2 case(s) of stage 'make' match case case"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("/stages/1/from"), std::string::npos) << o.err;
}

TEST(Study, RefusesWhatItsSchemaDoesNotAllow) {
  TempDir dir("study");
  write_cases(dir);
  json s = study_file();
  s["stages"][1]["mohr_coulomb"] = "yes";
  s["stages"][2]["resett"] = json::array();
  dir.write("study.json", s);
  const auto o = run_shell(cli() + " study study.json", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("/stages/1/mohr_coulomb"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("resett"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir.path() / "study_output")) << "nothing runs or is written";
}

TEST(Study, RefusesAnExpressionThatCannotEvaluateBeforeTheFirstRuns) {
  TempDir dir("study");
  write_cases(dir);
  json s = study_file();
  s["stages"][2]["set"]["/controllers/1/stress/value"] = "= ratoi * tau_ss(sigma_n)";
  dir.write("study.json", s);
  const auto o = run_shell(cli() + " study study.json", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("at /controllers/1/stress/value"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("ratoi"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir.path() / "study_output" / "consolidate")) << "no case ran";
}

TEST(Study, RefusesABadValueInAnyCaseBeforeTheFirstRuns) {
  TempDir dir("study");
  write_cases(dir);
  json s = study_file();
  s["stages"][2]["set"]["/run/duration"] = "= 0.002 * (0.6 - ratio) / 0.1";  // negative for the later ratio only
  dir.write("study.json", s);
  const auto o = run_shell(cli() + " study study.json", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("stage hold, case ratio-0.8_sigma_n-5000) at /run/duration"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir.path() / "study_output" / "consolidate")) << "no case ran";
}

}  // namespace
}  // namespace quicksand::test
