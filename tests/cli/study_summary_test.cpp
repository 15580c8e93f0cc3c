// `quicksand study` summary columns declared in the study file: a two-case free-fall study (the
// docs/examples case, 27 spheres, 10 ms, gravity over a matrix) whose summary reduces the
// template probe's energy.csv; checked against the file and against the closed form of a free
// fall from rest, E_k = M (g t)^2 / 2 (velocity Verlet is exact for a constant force).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "cli_support.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double every = 5e-4;                        // energy.csv's sample interval, s
constexpr double mass = 27 * 2500 * M_PI / 6 * 1e-9;  // 27 glass spheres of 1 mm, kg
constexpr double threshold =
    0.5 * mass * (9.81 * 3.25e-3) * (9.81 * 3.25e-3);         // E_k at 3.25 ms under 9.81 m/s^2, J
constexpr double window_from = 1.75e-3, window_to = 6.25e-3;  // s, between samples

json free_fall() {
  json c = json::parse(read_file(QUICKSAND_EXAMPLES_DIR "/free_fall.json"));
  c["run"]["duration"] = 0.01;
  c["run"]["gravity"] = {0, 0, -9.81};  // the study sets its z component
  c["run"]["output"] = {{"every", every}, {"progress", "none"}};
  c["sources"][0]["counts"] = {3, 3, 3};
  return c;
}

json study() {
  const json summary = {
      {{"name", "final_KE"},
       {"units", "J"},
       {"file", "energy.csv"},
       {"column", "kinetic_translational_J"},
       {"description", "the kinetic energy at the end"}},
      {{"name", "mean_KE"},
       {"units", "J"},
       {"file", "energy.csv"},
       {"column", "kinetic_translational_J"},
       {"reduce", "mean"},
       {"from", window_from},
       {"to", window_to}},
      {{"name", "t_KE_above"},
       {"units", "s"},
       {"file", "energy.csv"},
       {"column", "kinetic_translational_J"},
       {"reduce", "first_time"},
       {"above", threshold}},
      {{"name", "onset_s"}, {"file", "failure.json"}, {"pointer", "/slip_onset/time_s"}}};
  return {{"stages",
           {{{"name", "fall"},
             {"case", "fall.json"},
             {"matrix", {{"g", {9.81, 6.54}}}},
             {"set", {{"/run/gravity/2", "= -g"}}},
             {"summary", summary}}}}};
}

// The time-weighted (trapezoidal) mean of energy.csv's kinetic energy over the rows in the window.
double trapezoid_mean(const Csv& energy) {
  const auto t = energy.column("time_s"), e = energy.column("kinetic_translational_J");
  double area = 0, first = -1, last = -1;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < window_from || t[i] > window_to) continue;
    if (first < 0)
      first = t[i];
    else
      area += 0.5 * (e[i] + e[i - 1]) * (t[i] - t[i - 1]);
    last = t[i];
  }
  return area / (last - first);
}

TEST(StudySummary, DeclaredColumnsReduceEachCasesSeries) {
  TempDir dir("study_summary");
  dir.write("fall.json", free_fall());
  dir.write("study.json", study());
  const auto o = run_shell(cli() + " study study.json", dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.out << o.err;
  const fs::path out = dir.path() / "study_output";
  const Csv summary(out / "summary.csv");
  ASSERT_EQ(summary.rows(), 2u);
  const auto g = summary.column("g"), final_ke = summary.column("final_KE"),
             mean_ke = summary.column("mean_KE"), t_above = summary.column("t_KE_above"),
             onset = summary.column("onset_s");
  const char* folders[] = {"g-9.81", "g-6.54"};  // the matrix's order
  for (std::size_t row = 0; row < 2; ++row) {
    const Csv energy(out / "fall" / folders[row] / "energy.csv");
    const auto t = energy.column("time_s"), e = energy.column("kinetic_translational_J");
    SCOPED_TRACE("g = " + std::to_string(g[row]));
    // final: energy.csv's last row (printed with %.6g: 5e-6 relative), which is the closed form at
    // its time.
    EXPECT_NEAR(final_ke[row], e.back(), 5e-6 * e.back());
    EXPECT_NEAR(final_ke[row], 0.5 * mass * std::pow(g[row] * t.back(), 2), 6e-6 * e.back());
    // mean: the file's trapezoid over the window's rows; the closed form's mean over
    // [2, 6] ms, M g^2 (b^3 - a^3) / (6 (b - a)), within the trapezoid's error (h^2/6 of t^2: 0.3
    // %).
    EXPECT_NEAR(mean_ke[row], trapezoid_mean(energy), 5e-6 * mean_ke[row]);
    const double a = 2e-3, b = 6e-3;
    EXPECT_NEAR(mean_ke[row], mass * g[row] * g[row] * (b * b * b - a * a * a) / (6 * (b - a)),
                0.01 * mean_ke[row]);
    // first_time above: t* = sqrt(2 E / M) / g, taken at the first sample after it (within one
    // sample interval and one DEM step, 3 us).
    const double t_star = std::sqrt(2 * threshold / mass) / g[row];
    EXPECT_GE(t_above[row], t_star);
    EXPECT_LE(t_above[row], t_star + every + 3e-6);
    EXPECT_TRUE(std::isnan(onset[row])) << "a free fall writes no failure.json";
  }
  // summary.csv keeps every column (a stable header); summary.md prints only the filled ones and
  // says what was missing.
  const std::string csv = read_file(out / "summary.csv"), md = read_file(out / "summary.md");
  EXPECT_THAT(csv.substr(0, csv.find('\n')), ::testing::HasSubstr("p_f_Pa"));
  EXPECT_THAT(csv.substr(0, csv.find('\n')), ::testing::HasSubstr("onset_s"));
  const std::string md_header = md.substr(0, md.find('\n'));
  EXPECT_THAT(md_header, ::testing::HasSubstr("final_KE (J)"));
  EXPECT_THAT(md_header, ::testing::HasSubstr("t_KE_above (s)"));
  for (const char* unfilled : {"p_f", "τ", "σ_n", "friction drop", "onset_s"})
    EXPECT_THAT(md_header, ::testing::Not(::testing::HasSubstr(unfilled)));
  EXPECT_THAT(md, ::testing::HasSubstr("Columns:\n\n- final_KE: the kinetic energy at the end\n"));
  EXPECT_THAT(md, ::testing::HasSubstr("- fall/g-9.81: onset_s: no file failure.json"));
  EXPECT_THAT(md, ::testing::HasSubstr("- fall/g-6.54: onset_s: no file failure.json"));
}

TEST(StudySummary, RefusesDeclarationsWhoseKeysDoNotFit) {
  TempDir dir("study_summary");
  dir.write("fall.json", free_fall());
  json s = study();
  s["stages"][0]["summary"][1].erase("from");
  s["stages"][0]["summary"][1]["reduce"] = "final";
  dir.write("study.json", s);
  auto o = run_shell(cli() + " study study.json --dry-run", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, ::testing::HasSubstr("/stages/0/summary/1/to"));
  s = study();
  s["stages"][0]["summary"][0]["name"] = "g";
  dir.write("study.json", s);
  o = run_shell(cli() + " study study.json --dry-run", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, ::testing::HasSubstr("/stages/0/summary/0/name"));
  s = study();
  s["stages"][0]["summary"][2]["reduce"] = "median";
  dir.write("study.json", s);
  o = run_shell(cli() + " study study.json --dry-run", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err, ::testing::HasSubstr("/stages/0/summary/2/reduce"));
}

}  // namespace
}  // namespace quicksand::test
