#pragma once
#include <cstddef>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "slurm_launcher.hpp"
#include "study_plan.hpp"

namespace quicksand::cli::study {

/// How to run a plan.
struct RunLimits {
  std::optional<std::size_t> jobs;        ///< overrides the study's jobs
  std::optional<std::size_t> most_cases;  ///< stop after starting this many case runs (a partial run)
  std::optional<std::size_t> threads;     ///< threads per case; absent: case_threads()
  /// MPI ranks per case (each case as `mpirun -np ranks quicksand run ...`; QUICKSAND_MPIRUN
  /// replaces "mpirun -np"); absent: one process per case.
  std::optional<std::size_t> ranks;
  /// Each case as a SLURM batch job instead of a local process (ranks and threads from these
  /// settings; `jobs` caps the jobs in the queue at once).
  std::optional<SlurmSettings> slurm;
};

/// The command that starts a case's `run_command` over `ranks` MPI ranks: `launcher` (default
/// "mpirun -np") followed by the rank count, or the command itself for none. Stateless.
std::string over_ranks(const std::string& run_command, std::optional<std::size_t> ranks, const std::string& launcher);

/// The threads each case gets when `workers` cases run at once on `cores` cores:
/// max(1, cores / workers), so that workers x threads <= cores (a case's own /run/threads wins).
std::size_t case_threads(std::size_t cores, std::size_t workers);

/// Runs the plan's stages in order, the cases of a stage up to `jobs` at a time, each as
/// `quicksand run` into its output folder. A case whose folder says "completed" (or "diverged")
/// is skipped; one that was interrupted resumes from its last checkpoint. A stage with
/// mohr_coulomb fits tau = c + mu sigma_n over its cases' steady states, and later stages may
/// use tau_ss(sigma), mu_mc and c_mc in their expressions. Writes study.log (every start and
/// end), mohr_coulomb.json and summary.csv / summary.md in the plan's output folder. Returns the
/// number of cases that did not complete. Each case runs with OMP_NUM_THREADS set to
/// `limits.threads`, else case_threads() of the cores available and the cases at once, unless
/// the driver's environment sets OMP_NUM_THREADS itself (then the cases inherit it).
/// With `limits.slurm` each case is a batch job instead (its script in job_folder()): the driver
/// submits a stage's cases once the stages above it are complete, up to `jobs` in the queue at
/// once, waits for each (squeue), and logs submit/resubmit/wait and how each ended (job=ID); a
/// case already in the queue is waited for, not submitted again. Before the first submission it
/// checks sbatch is there and takes the first case's job (--test-only); a refusal then or later
/// stops the study (SchedulerError naming the case, after the summary of what is done), and a
/// signal to the driver leaves the queued jobs where they are.
std::size_t run_study(const StudyPlan& plan, const std::filesystem::path& quicksand, const RunLimits& limits);

/// The `--set` texts of case `c` that can be computed before any stage has run (an expression
/// needing an earlier stage's fit is left out): for checking its case file up front.
std::vector<std::string> checkable_sets(const Stage& stage, const StudyCase& c, const StudyPlan& plan);

/// Prints what run_study would do, without running anything: each stage's cases, their status
/// and their `quicksand run` command lines (an expression that needs an earlier stage's fit is
/// shown as written); with `limits.slurm`, each case's batch script instead of its command line.
void print_plan(const StudyPlan& plan, const std::filesystem::path& quicksand, std::ostream& out, const RunLimits& limits);

}  // namespace quicksand::cli::study
