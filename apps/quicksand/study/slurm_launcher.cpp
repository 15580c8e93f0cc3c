#include "slurm_launcher.hpp"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

namespace quicksand::cli::study {

namespace fs = std::filesystem;
using nlohmann::json;

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

SlurmSettings slurm_settings(const json& launcher) {
  SlurmSettings s;
  s.partition = launcher.value("partition", "");
  s.account = launcher.value("account", "");
  s.time_limit = launcher.value("time_limit", "");
  s.driver_time_limit = launcher.value("driver_time_limit", "");
  if (launcher.contains("nodes_per_case"))
    s.nodes_per_case = launcher["nodes_per_case"].get<std::size_t>();
  s.ranks_per_case = launcher.value("ranks_per_case", std::size_t{1});
  s.threads_per_rank = launcher.value("threads_per_rank", std::size_t{1});
  s.sbatch_args = launcher.value("sbatch_args", std::vector<std::string>{});
  s.srun = launcher.value("srun", "srun");
  s.signal_before_limit = launcher.value("signal_before_limit", 120);
  s.poll_seconds = launcher.value("poll_seconds", 10.0);
  s.resubmit_interrupted = launcher.value("resubmit_interrupted", std::size_t{10});
  return s;
}

namespace {
// A job's "#!/bin/sh" and the #SBATCH lines both our scripts have: its name, working directory,
// output file, `tasks` tasks (spread over `nodes` where given) of `threads` CPUs each, and where
// set the time limit and the settings' partition and account.
std::string sbatch_header(const std::string& job_name, const fs::path& workdir,
                          const fs::path& output_file, std::size_t tasks,
                          std::optional<std::size_t> nodes, std::size_t threads,
                          const std::string& time_limit, const SlurmSettings& s) {
  std::string text = "#!/bin/sh\n";
  const auto option = [&text](const std::string& line) { text += "#SBATCH " + line + "\n"; };
  option("--job-name=" + job_name);
  option("--chdir=" + workdir.string());
  option("--output=" + output_file.string());
  option(fmt::format("--ntasks={}", tasks));
  if (nodes) {
    option(fmt::format("--nodes={}", *nodes));
    option(fmt::format("--ntasks-per-node={}", tasks / *nodes));
  }
  option(fmt::format("--cpus-per-task={}", threads));
  if (!time_limit.empty()) option("--time=" + time_limit);
  if (!s.partition.empty()) option("--partition=" + s.partition);
  if (!s.account.empty()) option("--account=" + s.account);
  return text;
}
}  // namespace

std::string batch_script(const SlurmSettings& s, const std::string& job_name,
                         const fs::path& job_folder, const fs::path& case_log,
                         const std::string& run_command) {
  std::string text =
      sbatch_header(job_name, job_folder, job_folder / "slurm-%j.out", s.ranks_per_case,
                    s.nodes_per_case, s.threads_per_rank, s.time_limit, s);
  if (s.signal_before_limit > 0)
    text += fmt::format("#SBATCH --signal=TERM@{}\n", s.signal_before_limit);
  for (const auto& a : s.sbatch_args) text += "#SBATCH " + a + "\n";
  text += fmt::format("\nexport OMP_NUM_THREADS={}\n", s.threads_per_rank);
  text += fmt::format("{} --ntasks={} --cpus-per-task={} {} > {} 2>&1\n", s.srun, s.ranks_per_case,
                      s.threads_per_rank, run_command, shell_quote(case_log.string()));
  text +=
      "code=$?\necho \"quicksand study: the case's run ended with exit code $code\"\nexit $code\n";
  return text;
}

std::string driver_script(const SlurmSettings& s, const std::string& job_name,
                          const fs::path& output, const fs::path& workdir,
                          const std::string& driver_command) {
  return sbatch_header(job_name, workdir, output / "driver-%j.out", 1, std::nullopt, 1,
                       s.driver_time_limit, s) +
         "\nexec " + driver_command + "\n";
}

namespace slurm {
namespace {
struct Output {
  int code = -1;
  std::string text;  // stdout and stderr
};

// Runs `command` with /bin/sh, its stdout and stderr together.
Output run(const std::string& command) {
  Output o;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return o;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;)
    o.text.append(buffer, n);
  const int status = ::pclose(pipe);
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  while (!o.text.empty() && (o.text.back() == '\n' || o.text.back() == ' ')) o.text.pop_back();
  return o;
}

// sbatch with `arguments`. A driver that is itself a job (--detach) passes on its environment
// (sbatch --export=ALL), but not its own job's SLURM_* variables, which srun would read as
// settings of the case's job.
Output sbatch(const std::string& arguments) {
  return run(
      "unset $(env | sed -n 's/^\\(SLURM_[A-Za-z0-9_]*\\)=.*/\\1/p' | grep -vx SLURM_CONF); "
      "sbatch " +
      arguments);
}

std::string first_word(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\n");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_first_of(" \t\n+", begin) - begin);
}
}  // namespace

bool available() { return run("command -v sbatch").code == 0; }

std::optional<std::string> refusal(const fs::path& script) {
  const Output o = sbatch("--test-only " + shell_quote(script.string()));
  if (o.code == 0) return std::nullopt;
  return o.text.empty() ? fmt::format("sbatch --test-only exited with {}", o.code) : o.text;
}

std::string submit(const fs::path& script) {
  const Output o = sbatch("--parsable " + shell_quote(script.string()));
  const std::string id = o.text.substr(0, o.text.find(';'));  // "ID" or "ID;CLUSTER"
  if (o.code != 0 || id.empty() || id.find_first_not_of("0123456789_") != std::string::npos)
    throw SchedulerError(o.text.empty() ? fmt::format("sbatch exited with {}", o.code) : o.text);
  return id;
}

QueueState queue_state(const std::string& job_id) {
  const Output o = run("squeue -h -j " + shell_quote(job_id) + " -o %T");
  if (o.code != 0) {
    if (o.text.find("Invalid job id") != std::string::npos) return {QueueState::Kind::gone, ""};
    return {QueueState::Kind::unknown, o.text};
  }
  const std::string word = first_word(o.text);
  if (word.empty()) return {QueueState::Kind::gone, ""};
  const bool waiting = word == "PENDING" || word == "REQUEUED" || word == "REQUEUE_HOLD" ||
                       word == "REQUEUE_FED" || word == "SUSPENDED" || word == "RESV_DEL_HOLD";
  return {waiting ? QueueState::Kind::queued : QueueState::Kind::running, word};
}

std::string final_state(const std::string& job_id) {
  const Output shown = run("scontrol -o show job " + shell_quote(job_id));
  if (const auto at = shown.text.find("JobState="); shown.code == 0 && at != std::string::npos)
    return first_word(shown.text.substr(at + 9));
  const Output sacct = run("sacct -n -X -P -o State -j " + shell_quote(job_id));
  return sacct.code == 0 ? first_word(sacct.text) : "";
}

std::optional<std::string> find_job(const std::string& job_name, const fs::path& workdir) {
  const Output o = run("squeue -h -u \"$(id -un)\" -n " + shell_quote(job_name) + " -o '%i|%Z'");
  if (o.code != 0) return std::nullopt;
  std::size_t start = 0;
  while (start < o.text.size()) {
    const std::size_t end = std::min(o.text.find('\n', start), o.text.size());
    const std::string line = o.text.substr(start, end - start);
    const auto bar = line.find('|');
    if (bar != std::string::npos && fs::path(line.substr(bar + 1)) == workdir)
      return line.substr(0, bar);
    start = end + 1;
  }
  return std::nullopt;
}
}  // namespace slurm

}  // namespace quicksand::cli::study
