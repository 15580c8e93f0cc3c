// `quicksand study --launcher slurm`: every case a SLURM batch job. The cluster tests start a
// real one-node cluster of Debian's slurm-wlm and munge in a folder of their own
// (scripts/slurm_cluster.sh: the node is this host with its CPUs; root, free ports) and stop it at
// their end; they are skipped, saying why, only where it cannot start. The others need no cluster:
// a missing sbatch, and a fake sbatch that refuses the second job.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "cli_support.hpp"
#include "study_cases.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A one-node SLURM cluster in `dir`/cluster for as long as the object lives. Its ports come from
// the test's pid, so that tests run side by side (ctest -j) each have their own.
class Cluster {
 public:
  explicit Cluster(const TempDir& dir) : dir_(dir.path() / "cluster") {
    // Ports below the ephemeral range (32768-60999); another pair where one is taken.
    for (int attempt = 0; attempt < 3; ++attempt) {
      const int port = 20000 + 2 * static_cast<int>((::getpid() + 1009 * attempt) % 6000);
      started_ =
          run_shell("QUICKSAND_SLURM_PORT=" + std::to_string(port) +
                        " " QUICKSAND_SOURCE_DIR "/scripts/slurm_cluster.sh start " + dir_.string(),
                    dir.path());
      if (up() || started_.err.find("port") == std::string::npos) break;
    }
  }
  ~Cluster() {
    run_shell(QUICKSAND_SOURCE_DIR "/scripts/slurm_cluster.sh stop " + dir_.string(),
              dir_.parent_path());
  }
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;
  bool up() const { return started_.exit_code == 0; }
  /// Why it did not start: the script's message and the daemons' last log lines.
  std::string why() const { return started_.err + started_.out; }
  /// The environment every command of the test gets: this cluster's configuration.
  std::string env() const { return "SLURM_CONF=" + (dir_ / "slurm.conf").string() + " "; }

 private:
  fs::path dir_;
  Outcome started_;
};

// A one-stage study through SLURM of one case of some seconds' wall time (1 s simulated, a
// checkpoint every 0.02 s); the case's folder.
fs::path write_long_study(const TempDir& dir) {
  json long_case = stack(1.0, json::array({servo(10000)}), true);
  long_case["run"]["checkpoint"] = {{"every", 0.02}};
  dir.write("long.json", long_case);
  dir.write("study.json", json{{"launcher", {{"type", "slurm"}, {"poll_seconds", 0.2}}},
                               {"stages", {{{"name", "long"}, {"case", "long.json"}}}}});
  return dir.path() / "study_output" / "long" / "case";
}

// A case resumed from a checkpoint of its own folder (its recorded command line has --restart
// of checkpoints/step_*) that completed, its shear series continuous from t = 0 to `duration`:
// the rows of the first job kept, the resumed one's after them.
void expect_resumed_to_its_end(const fs::path& c, double duration) {
  const auto record = json::parse(read_file(c / "resolved.json"));
  EXPECT_EQ(record["provenance"]["status"], "completed");
  EXPECT_NE(record["provenance"]["command_line"].get<std::string>().find(
                "--restart " + (c / "checkpoints/step_").string()),
            std::string::npos)
      << record["provenance"]["command_line"];
  const auto t = Csv(c / "shear.csv").column("time_s");
  ASSERT_GT(t.size(), 100u);
  EXPECT_LT(t.front(), 1e-3);
  EXPECT_NEAR(t.back(), duration, 1e-3);
  for (std::size_t k = 1; k < t.size(); ++k) ASSERT_GT(t[k], t[k - 1]) << "row " << k;
}

#define START_CLUSTER_OR_SKIP(cluster)                                                         \
  if (!(cluster).up())                                                                         \
  GTEST_SKIP() << "a one-node SLURM cluster could not start (it needs Debian's slurm-wlm and " \
                  "munge, root, and "                                                          \
                  "free TCP ports; scripts/test.sh installs the packages): "                   \
               << (cluster).why()

// The three-stage study through the cluster and as local processes, one of its hold cases
// cancelled (scancel) mid-run: the driver goes on with the others and reports it; --status shows
// it interrupted; the rerun resubmits only that case, from its last checkpoint; and the summary
// then equals the local launcher's uninterrupted one (1e-12). Each case's job script is kept in
// its folder.
TEST(SlurmCluster, RunsTheStudyToTheLocalLaunchersSummaryThroughACancelledCase) {
  TempDir dir("slurm");
  const Cluster cluster(dir);
  START_CLUSTER_OR_SKIP(cluster);
  write_cases(dir);
  json hold = json::parse(read_file(dir.path() / "hold.json"));
  hold["run"]["duration"] = 0.5;  // some seconds of wall time, to be cancelled in
  hold["run"]["checkpoint"] = {{"every", 0.01}};
  dir.write("hold.json", hold);
  json study = study_file();
  study["launcher"] = {{"poll_seconds", 0.2}};  // the local launcher ignores it
  dir.write("study.json", study);
  ASSERT_EQ(run_shell(cli() + " study study.json", dir.path()).exit_code, 0);
  fs::rename(dir.path() / "study_output", dir.path() / "local");
  const fs::path out = dir.path() / "study_output", c = out / "hold/ratio-0.5_sigma_n-5000";
  const std::string driver = cluster.env() + cli() + " study study.json --launcher slurm";
  auto o = run_shell("(" + driver + " > driver1.out 2>&1 & pid=$!; for i in $(seq 1200); do ls " +
                         (c / "checkpoints").string() +
                         "/step_* >/dev/null 2>&1 && break; sleep 0.05; done; " + cluster.env() +
                         "scancel $(cat " + (c / "slurm/job_id").string() +
                         "); wait $pid; echo driver=$?)",
                     dir.path());
  EXPECT_NE(o.out.find("driver=5"), std::string::npos)
      << o.out << read_file(dir.path() / "driver1.out") << study_logs(out);
  auto lines = log_lines(out / "study.log");
  EXPECT_EQ(count(lines, " submit "), 7) << "one job per case";
  EXPECT_GT(count(lines, " running=2"), 0) << "two jobs in the queue at once (jobs 2)";
  EXPECT_EQ(count(lines, " running=3"), 0) << "never more than jobs";
  EXPECT_EQ(count(lines, " done "), 6) << "the other cases went on";
  EXPECT_EQ(count(lines, " interrupted hold/ratio-0.5_sigma_n-5000"), 1);
  EXPECT_EQ(count(lines, " CANCELLED"), 1);
  auto status = run_shell(cluster.env() + cli() + " study study.json --status", dir.path());
  EXPECT_NE(status.out.find("interrupted (resumes from step_"), std::string::npos) << status.out;
  EXPECT_NE(status.out.find("\n6 done, 1 interrupted\n"), std::string::npos) << status.out;
  // The rerun: the cancelled case alone, from its checkpoint.
  o = run_shell(driver, dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.out << o.err << study_logs(out);
  lines = log_lines(out / "study.log");
  EXPECT_EQ(count(lines, " resubmit "), 1);
  EXPECT_EQ(count(lines, " resubmit hold/ratio-0.5_sigma_n-5000"), 1);
  EXPECT_EQ(count(lines, " skip "), 6);
  EXPECT_EQ(count(lines, " COMPLETED"), 7) << "SLURM's own record of each job that ended";
  expect_resumed_to_its_end(c, 0.5);
  expect_same_summaries(dir.path() / "local/summary.csv", out / "summary.csv", 1e-12);
  const std::string script = read_file(out / "hold/ratio-0.8_sigma_n-10000/slurm/job.sbatch");
  EXPECT_NE(script.find("#SBATCH --job-name=quicksand:hold/ratio-0.8_sigma_n-10000"),
            std::string::npos)
      << script;
  EXPECT_NE(script.find("srun --ntasks=1 --cpus-per-task=1 "), std::string::npos) << script;
  status = run_shell(cluster.env() + cli() + " study study.json --status", dir.path());
  EXPECT_EQ(status.exit_code, 0) << status.err;
  EXPECT_NE(status.out.find("\n7 done\n"), std::string::npos) << status.out;
}

// A case whose driver was stopped stays in the queue (--status: running, with its job id) and the
// rerun waits for that job instead of submitting another.
TEST(SlurmCluster, WaitsForTheQueuedJobOfAStoppedDriver) {
  TempDir dir("slurm");
  const Cluster cluster(dir);
  START_CLUSTER_OR_SKIP(cluster);
  const fs::path c = write_long_study(dir);
  const std::string driver = cluster.env() + cli() + " study study.json";
  // The driver stopped (SIGTERM) while its case runs: the job goes on.
  auto o = run_shell(
      "(" + driver + " > driver1.out 2>&1 & pid=$!; for i in $(seq 600); do ls " +
          (c / "checkpoints").string() +
          "/step_* >/dev/null 2>&1 && break; sleep 0.1; done; kill -TERM $pid; wait $pid; "
          "echo driver=$?; " +
          cluster.env() + "squeue -h -o %T -j $(cat " + (c / "slurm/job_id").string() + "); " +
          driver + " --status)",
      dir.path());
  EXPECT_NE(o.out.find("driver=6\nRUNNING\n"), std::string::npos)
      << o.out << o.err << read_file(dir.path() / "driver1.out");
  EXPECT_NE(
      o.out.find("running (job " +
                 read_file(c / "slurm/job_id").substr(0, read_file(c / "slurm/job_id").size() - 1) +
                 " RUNNING)"),
      std::string::npos)
      << o.out;
  // The rerun waits for that job, which completes.
  o = run_shell(driver, dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.out << o.err << study_logs(dir.path() / "study_output");
  const auto lines = log_lines(dir.path() / "study_output/study.log");
  EXPECT_EQ(count(lines, " submit long/case"), 1)
      << "the queued job was waited for, not submitted again";
  EXPECT_EQ(count(lines, " left-in-queue long/case"), 1);
  EXPECT_EQ(count(lines, " wait long/case"), 1);
  EXPECT_EQ(count(lines, " done long/case"), 1);
  EXPECT_EQ(count(lines, " resubmit "), 0);
  EXPECT_EQ(json::parse(read_file(c / "resolved.json"))["provenance"]["status"], "completed");
}

// A job the scheduler stops early: SIGTERM to its steps, as SLURM sends it before the time limit
// (--signal=TERM@s; sent here with scancel --signal, since SLURM's own timer fires only every
// ~30 s). The case checkpoints and its job ends FAILED with exit code 6 (not CANCELLED), so the
// driver resubmits it from that checkpoint, and it completes.
TEST(SlurmCluster, ResubmitsACaseTheSchedulerStoppedFromItsCheckpoint) {
  TempDir dir("slurm");
  const Cluster cluster(dir);
  START_CLUSTER_OR_SKIP(cluster);
  const fs::path c = write_long_study(dir), out = dir.path() / "study_output";
  const auto o = run_shell(
      "(" + cluster.env() + cli() +
          " study study.json > driver.out 2>&1 & pid=$!; for i in $(seq 600); do ls " +
          (c / "checkpoints").string() + "/step_* >/dev/null 2>&1 && break; sleep 0.1; done; " +
          cluster.env() + "scancel --signal=TERM $(cat " + (c / "slurm/job_id").string() +
          "); wait $pid; echo driver=$?)",
      dir.path());
  EXPECT_NE(o.out.find("driver=0"), std::string::npos)
      << o.out << read_file(dir.path() / "driver.out") << study_logs(out);
  const auto lines = log_lines(out / "study.log");
  EXPECT_EQ(count(lines, " submit long/case"), 1);
  EXPECT_EQ(count(lines, " interrupted long/case"), 1);
  EXPECT_EQ(count(lines, " FAILED"), 1) << "the stopped job's own state";
  EXPECT_EQ(count(lines, " resubmit long/case"), 1);
  EXPECT_EQ(count(lines, " done long/case"), 1);
  expect_resumed_to_its_end(c, 1.0);
}

// --detach: the driver itself becomes a one-CPU job and the command returns; a second driver of
// the same study is refused while the first is in the queue; the study completes on its own.
TEST(SlurmCluster, DetachedDriverRunsTheStudyAsAJobOfItsOwn) {
  TempDir dir("slurm");
  const Cluster cluster(dir);
  START_CLUSTER_OR_SKIP(cluster);
  write_cases(dir);
  json study = study_file();
  study["launcher"] = {{"type", "slurm"}, {"poll_seconds", 0.2}};
  study["jobs"] = 1;  // the driver holds one of the node's two CPUs
  dir.write("study.json", study);
  auto o = run_shell(cluster.env() + cli() + " study study.json --detach", dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.out << o.err;
  EXPECT_NE(o.out.find("study: its driver is job "), std::string::npos) << o.out;
  const std::string id = read_file(dir.path() / "study_output/driver_job_id");
  o = run_shell(cluster.env() + cli() + " study study.json --detach", dir.path());
  EXPECT_EQ(o.exit_code, 5);
  EXPECT_NE(o.err.find("the study's driver is job " + id.substr(0, id.size() - 1) + " already"),
            std::string::npos)
      << o.err;
  o = run_shell("for i in $(seq 1200); do [ -z \"$(" + cluster.env() +
                    "squeue -h)\" ] && break; sleep 0.1; done; " + cluster.env() + "squeue -h",
                dir.path());
  EXPECT_EQ(o.out, "") << "the driver and its jobs ended within 120 s";
  const fs::path out = dir.path() / "study_output";
  EXPECT_NE(read_file(out / ("driver-" + id.substr(0, id.size() - 1) + ".out"))
                .find("0 case(s) not complete"),
            std::string::npos)
      << study_logs(out);
  const auto status = run_shell(cluster.env() + cli() + " study study.json --status", dir.path());
  EXPECT_NE(status.out.find("\n7 done\n"), std::string::npos) << status.out;
  EXPECT_TRUE(fs::exists(out / "summary.csv"));
}

// A case over two MPI ranks that srun starts inside its job (PMIx): the run finds its ranks from
// SLURM_STEP_NUM_TASKS and splits the box. Skipped where the build has no MPI or srun no PMIx.
TEST(SlurmCluster, RunsACaseOverTwoRanksThatSrunStarts) {
  TempDir dir("slurm");
  if (run_shell(cli() + " --version", dir.path()).out.find("MPI domain decomposition: on") ==
      std::string::npos)
    GTEST_SKIP() << "needs an MPI build (libopenmpi-dev)";
  const Cluster cluster(dir);
  START_CLUSTER_OR_SKIP(cluster);
  if (run_shell(cluster.env() + "srun --mpi=list", dir.path()).out.find("pmix") ==
      std::string::npos)
    GTEST_SKIP() << "this SLURM's srun has no PMIx plugin";
  dir.write("consolidate.json", stack(0.002, json::array({servo(10000)}), true));
  dir.write("study.json",
            json{{"launcher",
                  {{"type", "slurm"},
                   {"poll_seconds", 0.2},
                   {"ranks_per_case", 2},
                   {"srun", "srun --mpi=pmix"}}},
                 {"stages", {{{"name", "consolidate"}, {"case", "consolidate.json"}}}}});
  // OpenMPI's shared memory without its ptrace-based single copy, which containers often forbid
  // (the job gets the driver's environment).
  const auto o =
      run_shell("OMPI_MCA_btl=self,vader OMPI_MCA_btl_vader_single_copy_mechanism=none " +
                    cluster.env() + cli() + " study study.json",
                dir.path());
  const fs::path out = dir.path() / "study_output";
  ASSERT_EQ(o.exit_code, 0) << o.out << o.err << study_logs(out);
  EXPECT_NE(read_file(out / "consolidate/case/run.log").find("ranks: 2 as 2 x 1 x 1 bricks"),
            std::string::npos)
      << read_file(out / "consolidate/case/run.log");
  EXPECT_NE(read_file(out / "consolidate/case/slurm/job.sbatch")
                .find("srun --mpi=pmix --ntasks=2 --cpus-per-task=1 "),
            std::string::npos);
}

// A partition the cluster does not have: refused (sbatch --test-only) before anything is
// submitted, with SLURM's message and the case named.
TEST(SlurmCluster, RefusesABadPartitionBeforeSubmittingAnything) {
  TempDir dir("slurm");
  const Cluster cluster(dir);
  START_CLUSTER_OR_SKIP(cluster);
  write_cases(dir);
  const auto o = run_shell(
      cluster.env() + cli() + " study study.json --launcher slurm --partition nosuchpartition",
      dir.path());
  EXPECT_EQ(o.exit_code, 5);
  EXPECT_NE(o.err.find("SLURM refused the job of stage consolidate, case case (sbatch --test-only, "
                       "nothing submitted)"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("invalid partition"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir.path() / "study_output/consolidate/case/slurm/job_id"));
  EXPECT_EQ(run_shell(cluster.env() + "squeue -h", dir.path()).out, "") << "nothing in the queue";
  const auto status = run_shell(cluster.env() + cli() + " study study.json --status", dir.path());
  EXPECT_NE(status.out.find("\n7 pending\n"), std::string::npos) << status.out;
}

// No sbatch on PATH: the study stops before the first case, saying so.
TEST(SlurmLauncher, StopsWhereSbatchIsMissing) {
  TempDir dir("slurm");
  write_cases(dir);
  fs::create_directories(dir.path() / "bin");
  for (const char* tool : {"sh", "cat", "id"})
    fs::create_symlink("/bin/" + std::string(tool), dir.path() / "bin" / tool);
  const auto o = run_shell(
      "PATH=" + (dir.path() / "bin").string() + " " + cli() + " study study.json --launcher slurm",
      dir.path());
  EXPECT_EQ(o.exit_code, 5);
  EXPECT_NE(o.err.find("cannot submit stage consolidate, case case: sbatch is not on PATH"),
            std::string::npos)
      << o.err;
}

// sbatch refusing a job mid-study (here a fake one, as a QOS limit would): the study stops with
// SLURM's message and the case named; what was submitted is recorded, nothing after is submitted.
TEST(SlurmLauncher, StopsWhenSbatchRefusesAJobNamingTheCase) {
  TempDir dir("slurm");
  write_cases(dir);
  const fs::path bin = dir.path() / "bin";
  fs::create_directories(bin);
  // The fake: --test-only takes anything; the first job runs at once (its srun runs the command
  // as it is); the second is refused. squeue knows no job, so each is over once submitted.
  std::ofstream(bin / "sbatch")
      << "#!/bin/sh\n[ \"$1\" = --test-only ] && exit 0\n"
         "[ -e submitted ] && { echo 'sbatch: error: QOSMaxSubmitJobPerUserLimit' >&2; exit 1; }\n"
         "touch submitted; sh \"$2\" > /dev/null 2>&1; echo 41\n";
  std::ofstream(bin / "srun") << "#!/bin/sh\nshift 2\nexec \"$@\"\n";
  std::ofstream(bin / "squeue") << "#!/bin/sh\nexit 0\n";
  for (const char* tool : {"sbatch", "srun", "squeue"})
    fs::permissions(bin / tool, fs::perms::owner_all);
  const auto o = run_shell(
      "PATH=" + bin.string() + ":$PATH " + cli() + " study study.json --launcher slurm --jobs 1",
      dir.path());
  EXPECT_EQ(o.exit_code, 5);
  EXPECT_NE(o.err.find("SLURM refused the job of stage calibrate, case sigma_n-5000: sbatch: "
                       "error: QOSMaxSubmitJobPerUserLimit"),
            std::string::npos)
      << o.err;
  const fs::path out = dir.path() / "study_output";
  EXPECT_EQ(read_file(out / "consolidate/case/slurm/job_id"), "41\n")
      << "the submitted job is recorded";
  const auto lines = log_lines(out / "study.log");
  EXPECT_EQ(count(lines, " submit "), 1);
  EXPECT_EQ(count(lines, " refused calibrate/sigma_n-5000"), 1);
  EXPECT_EQ(count(lines, "# SLURM refused the job of stage calibrate, case sigma_n-5000"), 1);
  EXPECT_FALSE(fs::exists(out / "calibrate/sigma_n-10000/slurm/job_id"))
      << "nothing is submitted after a refusal";
}

// The launcher's settings are checked before anything runs, on the command line (the flag named)
// and in the study file (its JSON pointer).
TEST(SlurmLauncher, RefusesBadSettingsBeforeTheStart) {
  TempDir dir("slurm");
  write_cases(dir);
  auto o = run_shell(cli() + " study study.json --launcher slurm --time-limit 2h", dir.path());
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.err.find("--time-limit \"2h\""), std::string::npos) << o.err;
  o = run_shell(cli() + " study study.json --partition debug", dir.path());
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.err.find("--partition is the SLURM launcher's: add --launcher slurm"),
            std::string::npos)
      << o.err;
  o = run_shell(cli() + " study study.json --launcher slurm --ranks-per-case 6 --nodes-per-case 4",
                dir.path());
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(o.err.find("6 rank(s) per case do not spread evenly over 4 node(s)"), std::string::npos)
      << o.err;
  json study = study_file();
  study["output"] = "study output";  // a space: #SBATCH lines cannot quote it
  dir.write("study.json", study);
  o = run_shell(cli() + " study study.json --launcher slurm", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("holds a space, a quote, a backslash or a %"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir.path() / "study output"));
  study = study_file();
  study["launcher"] = {{"type", "slurm"}, {"threads_per_rank", 0}};
  dir.write("study.json", study);
  o = run_shell(cli() + " study study.json", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("/launcher/threads_per_rank"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir.path() / "study_output"));
}

}  // namespace
}  // namespace quicksand::test
