#pragma once
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "study_plan.hpp"

namespace quicksand::cli::study {

/// The status its run recorded in a case's output folder (resolved.json: running, completed,
/// diverged, interrupted, failed), or empty when there is none.
std::string recorded_status(const std::filesystem::path& output);

/// The case's last periodic checkpoint (checkpoints/step_*), if it wrote one.
std::optional<std::filesystem::path> last_checkpoint(const std::filesystem::path& output);

/// The folder inside a case's output folder that holds its SLURM job: job.sbatch (the script
/// last submitted), job_id (its id) and slurm-ID.out (each job's own output).
std::filesystem::path job_folder(const StudyCase& c);

/// The SLURM job name of a case: "quicksand:STAGE/CASE".
std::string job_name(const StudyCase& c);

/// The id of the case's job that is in the queue now (pending or running), from its job_id
/// record or, failing that, squeue (a job by its name and working directory); none if none is.
std::optional<std::string> job_in_queue(const StudyCase& c);

/// Where a case stands, for `quicksand study --status`.
struct CaseState {
  /// pending (not started), queued, running, done, failed or interrupted
  std::string word;
  std::string detail;  ///< its job or process, how it ended, where it resumes
};

/// The case's state from its folder, its job record and the scheduler (squeue, then scontrol or
/// sacct for a job that left the queue): done for a completed (or diverged) run; queued or
/// running while its job is in the queue or a live process holds its folder; interrupted for a
/// run that stopped early and resumes (from its last checkpoint) when the study is rerun;
/// failed for one that ended with an error; pending when it never started.
CaseState case_state(const StudyCase& c);

/// Prints every case's state, stage by stage, and a count of each state.
void print_status(const StudyPlan& plan, std::ostream& out);

}  // namespace quicksand::cli::study
