#pragma once
#include <atomic>
#include <mutex>
#include <string>

#include "slurm_launcher.hpp"
#include "study_log.hpp"
#include "study_plan.hpp"

namespace quicksand::cli::study {

/// The first refusal of the scheduler, with the case it refused (the study stops on it).
struct SchedulerRefusal {
  std::mutex mutex;
  std::string message;  ///< empty while none
  /// Keeps "SLURM refused the job of stage S, case C: WHAT" unless an earlier refusal is kept.
  void keep(const StudyCase& c, const std::string& what);
};

/// The batch script of case `c` running `command` (its `quicksand run` line): batch_script() with
/// the case's job name, job folder and log.
std::string case_script(const StudyCase& c, const std::string& command, const SlurmSettings& s);

/// Submits case `c` as a batch job (its script in job_folder(c), `--restart` from its last
/// checkpoint where it has one), unless a job of it is in the queue already, and waits while it
/// is there, asking squeue every poll_seconds; logs each step (submit, resubmit, wait, and how it
/// ended with SLURM's state). A job the scheduler ended early (its time limit's signal, TIMEOUT,
/// PREEMPTED, NODE_FAIL: anything but scancel) is resubmitted up to resubmit_interrupted times.
/// A refusal is kept in `refused` and sets `stop`; `stop` or a signal to the driver leaves the job
/// in the queue (recorded: the rerun waits for it instead of submitting another). `running`
/// counts the study's jobs in the queue.
void run_slurm_case(const StudyCase& c, const std::string& command, const SlurmSettings& s,
                    StudyLog& log, std::atomic<int>& running, std::atomic<bool>& stop,
                    SchedulerRefusal& refused);

/// Every case folder of the plan can be named in #SBATCH lines (no space, quote, backslash or
/// %): ConfigError at /output otherwise. Checked before anything is written.
void check_case_folders(const StudyPlan& plan);

/// Before anything is submitted: sbatch is on PATH, and sbatch --test-only takes `first`'s job
/// (partition, account, time and size limits); SchedulerError naming the case otherwise.
void check_slurm_launch(const StudyCase& first, const std::string& command, const SlurmSettings& s);

/// Submits a study's driver (`driver_command`: the study command without --detach) as a one-CPU
/// job of its own (plan.output/driver.sbatch, its id in plan.output/driver_job_id, its output
/// plan.output/driver-ID.out) after sbatch --test-only took it; returns its id. SchedulerError
/// when sbatch is missing or refuses, or while an earlier driver of the study is in the queue.
std::string submit_driver(const StudyPlan& plan, const SlurmSettings& s,
                          const std::string& driver_command);

}  // namespace quicksand::cli::study
