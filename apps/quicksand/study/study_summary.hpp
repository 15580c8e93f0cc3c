#pragma once
#include "expression.hpp"
#include "study_plan.hpp"

namespace quicksand::cli::study {

/// Writes summary.csv and summary.md in the plan's output folder: one row per case with its
/// status and matrix values; tau_ss and sigma_n of a Mohr-Coulomb stage's cases; for the others
/// the constant shear and normal stresses applied (Pa), tau/tau_ss of the fit, p_f (the
/// layer-mean pore pressure at the slip onset of failure.json, Pa), the fit's prediction
/// p_f = sigma_n - (tau - c)/mu_MC, the time of the onset (s), the friction drop, and the plate's
/// velocity at the onset and its largest speed after it (m/s). `scope` holds the fit (tau_ss, mu_mc, c_mc) once it exists.
void write_summary(const StudyPlan& plan, const Scope& scope);

}  // namespace quicksand::cli::study
