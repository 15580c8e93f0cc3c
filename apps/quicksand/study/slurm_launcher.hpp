#pragma once
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace quicksand::cli::study {

/// `s` quoted for /bin/sh (in single quotes).
std::string shell_quote(const std::string& s);

/// How each case becomes a SLURM batch job: the study's "launcher" block
/// (schemas/study.schema.json, definitions/launcher) with the command line's flags over it.
struct SlurmSettings {
  std::string partition;          ///< sbatch --partition; empty: the cluster's default
  std::string account;            ///< sbatch --account; empty: the user's default
  std::string time_limit;         ///< sbatch --time, SLURM's forms; empty: the partition's
  std::string driver_time_limit;  ///< the --detach driver job's --time; empty: the partition's
  std::optional<std::size_t> nodes_per_case;  ///< sbatch --nodes (ranks spread evenly over them)
  std::size_t ranks_per_case = 1;             ///< sbatch --ntasks: MPI ranks of a case [ranks]
  std::size_t threads_per_rank = 1;       ///< sbatch --cpus-per-task and OMP_NUM_THREADS [threads]
  std::vector<std::string> sbatch_args;   ///< further options, one #SBATCH line each
  std::string srun = "srun";              ///< what starts the ranks in the job, before --ntasks
  int signal_before_limit = 120;          ///< SIGTERM this long before the time limit [s]; 0: none
  double poll_seconds = 10;               ///< between the driver's squeue calls [s]
  std::size_t resubmit_interrupted = 10;  ///< resubmissions of a job the scheduler ended early
};

/// The settings a validated, defaults-filled launcher block holds.
SlurmSettings slurm_settings(const nlohmann::json& launcher);

/// The batch script of one case: #SBATCH lines for its job (name, output into `job_folder`, which
/// is also its working directory, ranks, nodes, threads, time limit and early signal, partition,
/// account, the extra options), OMP_NUM_THREADS, then `run_command` started by srun with its
/// output into `case_log`; the script exits with the run's exit code. Stateless.
std::string batch_script(const SlurmSettings& settings, const std::string& job_name,
                         const std::filesystem::path& job_folder,
                         const std::filesystem::path& case_log, const std::string& run_command);

/// The batch script of a study's driver (`quicksand study --detach`): one task of one CPU in the
/// cases' partition and account, its output into `output`/driver-%j.out, started in `workdir`,
/// exec'ing `driver_command`. Stateless.
std::string driver_script(const SlurmSettings& settings, const std::string& job_name,
                          const std::filesystem::path& output, const std::filesystem::path& workdir,
                          const std::string& driver_command);

/// The scheduler refused or could not be reached: its own message.
class SchedulerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What squeue says of a job: in the queue (pending, running, ...), gone from it, or unknown
/// (the controller did not answer).
struct QueueState {
  enum class Kind { queued, running, gone, unknown } kind = Kind::unknown;
  std::string word;  ///< SLURM's state (PENDING, RUNNING, ...) or the error squeue printed
};

/// SLURM's client commands (sbatch, squeue, scontrol, sacct) as found on PATH, with SLURM_CONF as
/// the environment sets it. Stateless: every call asks the scheduler.
namespace slurm {
/// Whether sbatch is on PATH.
bool available();
/// `sbatch --test-only SCRIPT`: nothing if SLURM would take the job, else its message.
std::optional<std::string> refusal(const std::filesystem::path& script);
/// `sbatch --parsable SCRIPT`: the job id; SchedulerError with sbatch's message when it refuses.
std::string submit(const std::filesystem::path& script);
/// The job's state in the queue (squeue -j).
QueueState queue_state(const std::string& job_id);
/// How a job that left the queue ended (COMPLETED, TIMEOUT, CANCELLED, FAILED, ...) as scontrol
/// (while SLURM keeps the record, MinJobAge) or sacct (with accounting) says; empty when neither
/// knows.
std::string final_state(const std::string& job_id);
/// The id of this user's queued or running job named `job_name` whose working directory is
/// `workdir`, if any (a job submitted by a driver that died before recording its id).
std::optional<std::string> find_job(const std::string& job_name,
                                    const std::filesystem::path& workdir);
}  // namespace slurm

}  // namespace quicksand::cli::study
