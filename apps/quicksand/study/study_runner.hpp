#pragma once
#include <cstddef>
#include <filesystem>
#include <optional>

#include "study_plan.hpp"

namespace quicksand::cli::study {

/// How to run a plan.
struct RunLimits {
  std::optional<std::size_t> jobs;        ///< overrides the study's jobs
  std::optional<std::size_t> most_cases;  ///< stop after starting this many case runs (a partial run)
};

/// Runs the plan's stages in order, the cases of a stage up to `jobs` at a time, each as
/// `quicksand run` into its output folder. A case whose folder says "completed" (or "diverged")
/// is skipped; one that was interrupted resumes from its last checkpoint. A stage with
/// mohr_coulomb fits tau = c + mu sigma_n over its cases' steady states, and later stages may
/// use tau_ss(sigma), mu_mc and c_mc in their expressions. Writes study.log (every start and
/// end), mohr_coulomb.json and summary.csv / summary.md in the plan's output folder. Returns the
/// number of cases that did not complete.
std::size_t run_study(const StudyPlan& plan, const std::filesystem::path& quicksand, const RunLimits& limits);

}  // namespace quicksand::cli::study
