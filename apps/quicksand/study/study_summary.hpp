#pragma once
#include <string>
#include <vector>

#include "expression.hpp"
#include "study_plan.hpp"

namespace quicksand::cli::study {

/// Writes summary.csv and summary.md in the plan's output folder: one row per case with its
/// status and matrix values; tau_ss and sigma_n of a Mohr-Coulomb stage's cases; for the others
/// the constant shear and normal stresses applied (Pa), tau/tau_ss of the fit, p_f (the
/// layer-mean pore pressure at the slip onset of failure.json, Pa), the fit's prediction
/// p_f = sigma_n - (tau - c)/mu_MC, the time of the onset (s), the friction drop, and the plate's
/// velocity at the onset and its largest speed after it (m/s); then the columns the stages
/// declare (Stage::summary), each a number or empty. summary.csv has every column; summary.md
/// only those that some case fills, and under its table a line per declared value that is
/// missing, naming the case and why. `scope` holds the fit (tau_ss, mu_mc, c_mc) once it exists.
void write_summary(const StudyPlan& plan, const Scope& scope);

/// summary.csv's columns before the matrix keys and the built-in ones after them, which a
/// declared column may not be named as.
std::vector<std::string> built_in_summary_columns();

}  // namespace quicksand::cli::study
