#include "slurm_cases.hpp"

#include <fmt/format.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "../signals.hpp"
#include "case_state.hpp"
#include "quicksand/errors.hpp"

namespace quicksand::cli::study {

namespace fs = std::filesystem;

void SchedulerRefusal::keep(const StudyCase& c, const std::string& what) {
  std::lock_guard<std::mutex> lock(mutex);
  if (message.empty())
    message = fmt::format("SLURM refused the job of stage {}, case {}: {}", c.stage, c.name, what);
}

std::string case_script(const StudyCase& c, const std::string& command, const SlurmSettings& s) {
  return batch_script(s, job_name(c), job_folder(c), c.output.string() + ".log", command);
}

namespace {
// Whether `path` can stand in an #SBATCH line (which cannot quote).
bool fits_sbatch_line(const fs::path& path) {
  return path.string().find_first_of(" \t\n%\"'\\") == std::string::npos;
}

void write_file(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.string() + ".tmp";
  std::ofstream(tmp) << text;
  fs::rename(tmp, file);
}

// Writes the case's job.sbatch and submits it; its id is in job_id as soon as sbatch returns it
// (a driver killed in between leaves a job that job_in_queue() finds by name). SchedulerError
// when sbatch refuses: nothing was queued.
std::string submit_case(const StudyCase& c, const std::string& command, const SlurmSettings& s) {
  fs::create_directories(job_folder(c));
  write_file(job_folder(c) / "job.sbatch", case_script(c, command, s));
  const std::string id = slurm::submit(job_folder(c) / "job.sbatch");
  write_file(job_folder(c) / "job_id", id + "\n");
  return id;
}

// Sleeps `seconds` in short slices; false as soon as a signal reached the driver or `stop` is set.
bool pause(double seconds, const std::atomic<bool>& stop) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (stop || pending_signal() != 0) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return !stop && pending_signal() == 0;
}

// The case's job: the one in the queue, or a new one from its last checkpoint (or its start);
// empty when sbatch refused it (kept, and the study stops).
std::string queued_or_submitted(const StudyCase& c, const std::string& command,
                                const SlurmSettings& s, StudyLog& log, std::atomic<int>& running,
                                std::atomic<bool>& stop, SchedulerRefusal& refused) {
  if (const auto queued = job_in_queue(c)) {
    log.line("wait", c, ++running, *queued);
    return *queued;
  }
  const auto checkpoint = last_checkpoint(c.output);
  try {
    const std::string id = submit_case(
        c, checkpoint ? command + " --restart " + shell_quote(checkpoint->string()) : command, s);
    log.line(checkpoint ? "resubmit" : "submit", c, ++running, id);
    return id;
  } catch (const SchedulerError& e) {
    refused.keep(c, e.what());
    stop = true;
    log.line("refused", c, running);
    return "";
  }
}
}  // namespace

void run_slurm_case(const StudyCase& c, const std::string& command, const SlurmSettings& s,
                    StudyLog& log, std::atomic<int>& running, std::atomic<bool>& stop,
                    SchedulerRefusal& refused) {
  for (std::size_t resubmitted = 0;; ++resubmitted) {
    const std::string id = queued_or_submitted(c, command, s, log, running, stop, refused);
    if (id.empty()) return;
    bool told = false;  // of a controller that does not answer (the driver keeps asking)
    for (QueueState q; (q = slurm::queue_state(id)).kind != QueueState::Kind::gone;) {
      if (q.kind == QueueState::Kind::unknown && !told)
        log.note("squeue: " + q.word + " (still waiting for job " + id + ")"), told = true;
      if (!pause(s.poll_seconds, stop)) {
        log.line("left-in-queue", c, --running, id);
        return;
      }
    }
    const std::string status = recorded_status(c.output), end = slurm::final_state(id);
    const bool interrupted =
        status == "interrupted" || status == "running";  // ("running": killed without a word)
    const std::string event = status == "completed"  ? "done"
                              : status == "diverged" ? "diverged"
                              : interrupted          ? "interrupted"
                              : status.empty() && end == "CANCELLED"
                                  ? "cancelled"  // before its run started
                                  : "failed";
    log.line(event, c, --running, end.empty() ? id : id + " " + end);
    if (!interrupted || end.empty() || end == "CANCELLED" ||
        resubmitted >= s.resubmit_interrupted || stop || pending_signal() != 0)
      return;
  }
}

void check_case_folders(const StudyPlan& plan) {
  for (const auto& stage : plan.stages)
    for (const auto& c : stage.cases)
      if (!fits_sbatch_line(c.output))
        throw ConfigError(
            plan.file.string(),
            {{"/output",
              fmt::format("the case folder {} holds a space, a quote, a backslash or a %",
                          c.output.string()),
              {"the SLURM launcher writes folders into #SBATCH lines: choose an output folder "
               "without them"}}});
}

void check_slurm_launch(const StudyCase& first, const std::string& command,
                        const SlurmSettings& s) {
  if (!slurm::available())
    throw SchedulerError(fmt::format(
        "cannot submit stage {}, case {}: sbatch is not on PATH (the SLURM launcher needs "
        "SLURM's client commands sbatch, squeue and scontrol where the study runs)",
        first.stage, first.name));
  fs::create_directories(job_folder(first));
  const fs::path probe = job_folder(first) / "test_only.sbatch";
  write_file(probe, case_script(first, command, s));
  const auto refusal = slurm::refusal(probe);
  fs::remove(probe);
  if (refusal)
    throw SchedulerError(fmt::format(
        "SLURM refused the job of stage {}, case {} (sbatch --test-only, nothing submitted): {}",
        first.stage, first.name, *refusal));
}

std::string submit_driver(const StudyPlan& plan, const SlurmSettings& s,
                          const std::string& driver_command) {
  if (!slurm::available())
    throw SchedulerError(
        "cannot submit the study's driver: sbatch is not on PATH (the SLURM launcher needs SLURM's "
        "client commands "
        "sbatch, squeue and scontrol where the study is submitted)");
  for (const auto& folder : {plan.output, fs::current_path()})
    if (!fits_sbatch_line(folder))
      throw ConfigError(plan.file.string(),
                        {{"/output",
                          fmt::format("the folder {} holds a space, a quote, a backslash or a %",
                                      folder.string()),
                          {"the driver's job names it in #SBATCH lines: submit from, and write "
                           "into, folders without them"}}});
  fs::create_directories(plan.output);
  const fs::path record = plan.output / "driver_job_id";
  if (std::string id; std::ifstream(record) >> id) {
    const auto kind = slurm::queue_state(id).kind;
    if (kind == QueueState::Kind::queued || kind == QueueState::Kind::running)
      throw SchedulerError(fmt::format(
          "the study's driver is job {} already, in the queue: wait for it (or scancel {})", id,
          id));
  }
  const fs::path script = plan.output / "driver.sbatch";
  write_file(script, driver_script(s, "quicksand:study:" + plan.output.filename().string(),
                                   plan.output, fs::current_path(), driver_command));
  if (const auto refusal = slurm::refusal(script))
    throw SchedulerError(
        "SLURM refused the study's driver (sbatch --test-only, nothing submitted): " + *refusal);
  const std::string id = slurm::submit(script);
  write_file(record, id + "\n");
  return id;
}

}  // namespace quicksand::cli::study
