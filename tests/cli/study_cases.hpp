#pragma once
// The tiny three-stage study the study tests run (a plate sliding on a frozen stack of spheres):
// a consolidation, a calibration over a 2-value sigma_n matrix fitted by Mohr-Coulomb, and a
// hold whose shear stress refers to the fit; and what the tests compare of its output.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace quicksand::test {

/// A case of 128 frozen spheres (4 x 4 x 8, d = 1 mm) between a bottom and a top plate, run for
/// `duration` s with `controllers`, its shear probe every 0.1 ms; the spheres from a lattice
/// source when `with_sources` (else the case starts from an earlier stage).
nlohmann::json stack(double duration, const nlohmann::json& controllers, bool with_sources);

/// The servo on the top plate at `stress` Pa.
nlohmann::json servo(double stress);

/// The study file: consolidate, calibrate (sigma_n 5 and 10 kPa, Mohr-Coulomb), hold (tau as
/// 0.5 and 0.8 of tau_ss(sigma_n) at both sigma_n); 2 jobs at once.
nlohmann::json study_file();

/// Writes the three case files and study.json into `dir`.
void write_cases(const TempDir& dir);

/// A file's lines.
std::vector<std::string> log_lines(const std::filesystem::path& file);

/// How many of `lines` hold `what`.
int count(const std::vector<std::string>& lines, const std::string& what);

/// Expects two summary.csv files to have the same rows and columns, and every number within
/// `relative` of the first's (folders and names are not compared).
void expect_same_summaries(const std::filesystem::path& a, const std::filesystem::path& b,
                           double relative);

/// Every case's log of a study's output folder, with the study's log, for a failure message.
std::string study_logs(const std::filesystem::path& output);

}  // namespace quicksand::test
