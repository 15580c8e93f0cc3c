// Output timing and event stops through the CLI: sampling at every DEM step and at listed times
// (the family-wide "every" and "at" of probes and writers), and /run/stop/contacts_ended and
// /run/stop/particle_speed against a free fall and Hertz rebound (docs/theory.md §2.2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double g = 9.81;    // m/s^2
constexpr double gap = 1e-4;  // m, between the sphere's bottom and the floor at t = 0
constexpr double v0 = 1.0;    // m/s, downwards at t = 0

// A glass sphere falling onto a glass floor under gravity, elastic (e = 1), frictionless.
json falling_sphere(double duration) {
  const json particles = {{{"position", {0, 0, Glass::radius + gap}},
                           {"diameter", Glass::diameter},
                           {"material", "glass"},
                           {"velocity", {0, 0, -v0}}}};
  json c = contact_case(particles, 1.0, 0.0, {{"type", "hertz_mindlin"}}, duration);
  c["walls"] = floor_wall();
  c["run"]["gravity"] = {0, 0, -g};
  c["probes"] = json::array();
  return c;
}

json derived(const std::filesystem::path& out) {
  return json::parse(read_file(out / "resolved.json"))["provenance"]["derived"];
}

// gap = v0 t + g t^2 / 2 (velocity Verlet is exact under constant gravity); the sphere then hits at
// v = sqrt(v0^2 + 2 g gap) and stays in contact for the Hertz duration 2.94328 delta_max / v with
// m* = m, R* = R (docs/theory.md §2.2). Gravity during the contact (m g / F_max ~ 1e-4) changes
// that by ~5e-9 s, 2 % of a DEM step.
double contact_end() {
  const double fall = (-v0 + std::sqrt(v0 * v0 + 2 * g * gap)) / g;
  const double v = std::sqrt(v0 * v0 + 2 * g * gap);
  const double e = Glass::e_star(), r = Glass::radius, m = Glass::mass();
  const double delta_max = std::pow(15 * m * v * v / (16 * e * std::sqrt(r)), 0.4);
  return fall + 2.94328 * delta_max / v;
}

TEST(StopOnEvents, AReboundStopsWhenItsContactEnds) {
  TempDir dir("timing");
  json c = falling_sphere(1e-3);
  c["run"]["stop"] = {{"contacts_ended", {{"tag", 0}}}};
  const auto out = run_case(dir, "rebound", c);
  const json d = derived(out);
  EXPECT_EQ(d["stop_reason"], "contacts ended");
  // The run ends at the first step without a contact force: within one step of the analytic end.
  const double dt = d["dem_time_step_s"].get<double>();
  EXPECT_NEAR(d["end_time_s"].get<double>(), contact_end(), dt);
  EXPECT_GT(d["end_time_s"].get<double>(), contact_end() - 0.1 * dt);  // never before it
}

TEST(StopOnEvents, ARunStopsWhenAParticleSpeedCrossesAValue) {
  // Free fall from v0: |v| = v0 + g t exceeds v0 + g t1 at the first step after t1 = 5e-5 s.
  TempDir dir("timing");
  json c = falling_sphere(1e-3);
  const double t1 = 5e-5;
  c["run"]["stop"] = {{"particle_speed", {{"tag", 0}, {"above", v0 + g * t1}}}};
  const auto out = run_case(dir, "speed", c);
  const json d = derived(out);
  EXPECT_EQ(d["stop_reason"], "particle speed above");
  const double dt = d["dem_time_step_s"].get<double>();
  EXPECT_NEAR(d["end_time_s"].get<double>(), t1 + 0.5 * dt, 0.5 * dt + 1e-12);
}

TEST(StopOnEvents, AnUnknownTagIsRefused) {
  TempDir dir("timing");
  json c = falling_sphere(1e-3);
  c["run"]["stop"] = {{"contacts_ended", {{"tag", 7}}}};
  dir.write("c.json", c);
  const auto o = run_shell(cli() + " run c.json --output c", dir.path());
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find("/run/stop/contacts_ended/tag"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("no particle has tag 7"), std::string::npos) << o.err;
}

// The contact ends at ~1.47e-4 s, but the stop waits for 'after' = 3e-4 s; a checkpoint at
// 2e-4 s lies in between, so a restart from it must know that the sphere has touched the floor
// (else it would run to the duration), and resume the listed output times.
TEST(StopOnEvents, ARestartKeepsTheEventStateAndTheListedTimes) {
  TempDir dir("timing");
  json c = falling_sphere(1e-3);
  c["run"]["stop"] = {{"contacts_ended", {{"tag", 0}}}, {"after", 3e-4}};
  c["run"]["checkpoint"] = {{"every", 2e-4}};
  c["writers"] = {{{"type", "time_series"}, {"at", {1e-4, 2.5e-4, 3e-4}}}};
  const auto whole = run_case(dir, "whole", c);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(whole / "checkpoints")) files.push_back(e.path());
  ASSERT_EQ(files.size(), 1u);
  dir.write("resume.json", c);
  const auto o = run_shell(
      cli() + " run resume.json --output resumed --restart " + files[0].string(), dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const json a = derived(whole), b = derived(dir.path() / "resumed");
  EXPECT_EQ(a["stop_reason"], "contacts ended");
  EXPECT_EQ(b["stop_reason"], "contacts ended");
  EXPECT_EQ(a["end_time_s"], b["end_time_s"]);
  EXPECT_NEAR(a["end_time_s"].get<double>(), 3e-4, a["dem_time_step_s"].get<double>());
  const auto t_whole = Csv(whole / "time_series.csv").column("time_s");
  const auto t_resumed = Csv(dir.path() / "resumed" / "time_series.csv").column("time_s");
  ASSERT_EQ(t_whole.size(), 3u);
  // The row before the checkpoint comes from the checkpoint's own folder, the two after it from
  // the resumed run: every row once.
  ASSERT_EQ(t_resumed.size(), 3u);
  EXPECT_EQ(t_resumed, t_whole);
}

// A case may resume with other outputs than the checkpoint's: a writer and a probe added at the
// restart start there (before, their due times were read past the end of the checkpoint's).
TEST(OutputTiming, ARestartWithAddedOutputsStartsThem) {
  TempDir dir("timing");
  json c = falling_sphere(2e-4);
  c["run"]["checkpoint"] = {{"every", 1e-4}};
  const auto first = run_case(dir, "first", c);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(first / "checkpoints")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  c["writers"] = {{{"type", "time_series"}, {"every", 5e-5}}};
  c["probes"] = {{{"type", "particle_trace"}, {"at", {5e-5, 1.5e-4}}}};
  dir.write("more.json", c);
  const auto o =
      run_shell(cli() + " run more.json --output more --restart " + files[0].string(), dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const double dt = derived(first)["dem_time_step_s"].get<double>();
  const auto t = Csv(dir.path() / "more" / "time_series.csv").column("time_s");
  ASSERT_EQ(t.size(), 2u);  // on its grid from t = 0 after the restart (~1e-4 s): 1.5e-4, 2e-4 s
  EXPECT_NEAR(t[0], 1.5e-4, dt);
  EXPECT_NEAR(t[1], 2e-4, dt);
  const auto trace = Csv(dir.path() / "more" / "trace.csv").column("time_s");
  ASSERT_EQ(trace.size(), 1u);  // the listed time after the restart only
  EXPECT_NEAR(trace[0], 1.5e-4, dt);
}

TEST(OutputTiming, EveryZeroWritesOneRowPerDemStep) {
  TempDir dir("timing");
  json c = falling_sphere(1e-5);
  c["writers"] = {{{"type", "time_series"}, {"every", 0}}};
  const auto out = run_case(dir, "every", c);
  const json d = derived(out);
  const double dt = d["dem_time_step_s"].get<double>();
  const auto t = Csv(out / "time_series.csv").column("time_s");
  const auto steps = static_cast<std::size_t>(std::llround(d["end_time_s"].get<double>() / dt));
  ASSERT_EQ(t.size(), steps + 1);  // the initial state, then every step
  // time_s has 10 significant digits: a relative 1e-9 of the time.
  for (std::size_t k = 0; k < t.size(); ++k)
    EXPECT_NEAR(t[k], static_cast<double>(k) * dt, 1e-9 * t.back()) << k;
}

TEST(OutputTiming, AtListedTimesWritesAtThoseTimes) {
  TempDir dir("timing");
  json c = falling_sphere(2e-4);
  const std::vector<double> at = {1.234e-4, 0.0, 2e-5, 5e-5,
                                  5e-5 + 1e-9};  // any order; the last two share a step
  c["writers"] = {{{"type", "time_series"}, {"at", at}}};
  c["probes"] = {{{"type", "particle_trace"}, {"at", {3e-5}}}};
  const auto out = run_case(dir, "at", c);
  const double dt = derived(out)["dem_time_step_s"].get<double>();
  const auto t = Csv(out / "time_series.csv").column("time_s");
  const std::vector<double> expected = {0.0, 2e-5, 5e-5, 1.234e-4};
  ASSERT_EQ(t.size(), expected.size());
  // The first step at or after each listed time: within one step after it (and 10 digits).
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_GE(t[k], expected[k] - 1e-9 * expected[k]) << k;
    EXPECT_LT(t[k], expected[k] + dt) << k;
  }
  const auto trace = Csv(out / "trace.csv").column("time_s");
  ASSERT_EQ(trace.size(), 1u);  // no sample at t = 0: only the listed time
  EXPECT_GE(trace[0], 3e-5 - 1e-15);
  EXPECT_LT(trace[0], 3e-5 + dt);
}

}  // namespace
}  // namespace quicksand::test
