// Building beds through the CLI: random non-overlapping insertion of a truncated Gaussian size
// distribution, a gravity schedule, and LAMMPS data files written and read back.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

using nlohmann::json;

json random_bed(int count, unsigned seed) {
  json c = contact_case(json::array(), 0.5, 0.5, {{"type", "hertz_mindlin"}}, 1e-6);
  c["domain"] = {{"lower", {0, 0, 0}}, {"upper", {0.01, 0.01, 0.01}}, {"periodic", {true, true, false}}};
  c["walls"] = floor_wall();
  c["sources"] = {{{"type", "random_spheres"}, {"material", "glass"}, {"count", count}, {"mean_diameter", 1e-3},
                   {"lower", {0, 0, 0}}, {"upper", {0.01, 0.01, 0.01}}, {"seed", seed}}};
  c["probes"] = {{{"type", "particle_trace"}, {"every", 1.0}}, {{"type", "coordination"}, {"every", 1.0}}};
  return c;
}

TEST(RandomSpheres, PlacesTruncatedGaussianSpheresWithoutOverlap) {
  // 500 spheres in a 10 mm cube (solid fraction 0.27), periodic in x and y.
  TempDir dir("packing");
  const auto out = run_case(dir, "random", random_bed(500, 7));
  EXPECT_EQ(Csv(out / "coordination.csv").column("contacts")[0], 0.0);  // no overlap, across periodic faces too
  const Csv trace(out / "trace.csv");
  ASSERT_EQ(trace.rows(), 500u);
  const auto r = trace.column("radius_m"), z = trace.column("z_m");
  double sum = 0;
  for (std::size_t k = 0; k < r.size(); ++k) {
    sum += 2 * r[k];
    EXPECT_GE(2 * r[k], 0.7e-3);  // truncated at 3 sd
    EXPECT_LE(2 * r[k], 1.3e-3);
    EXPECT_GE(z[k] - r[k], 0.0);  // inside the non-periodic extent: not through the floor
    EXPECT_LE(z[k] + r[k], 0.01);
  }
  // The sample mean of 500 draws lies within 3 sd / sqrt(500) = 0.013 mm of 1 mm.
  EXPECT_NEAR(sum / 500, 1e-3, 0.013e-3);
}

TEST(RandomSpheres, TheSameSeedMakesTheSamePacking) {
  TempDir dir("packing");
  const auto a = run_case(dir, "a", random_bed(200, 3)), b = run_case(dir, "b", random_bed(200, 3));
  const auto c = run_case(dir, "c", random_bed(200, 4));
  EXPECT_EQ(read_file(a / "trace.csv"), read_file(b / "trace.csv"));
  EXPECT_NE(read_file(a / "trace.csv"), read_file(c / "trace.csv"));
}

TEST(RandomSpheres, AnOverfullBoxIsRefusedBeforeTheRun) {
  TempDir dir("packing");
  dir.write("full.json", random_bed(2000, 1));  // solid fraction 1.05: impossible
  const auto o = run_shell(cli() + " run full.json", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("at /sources/0/count"), std::string::npos) << o.err;
  // Refused from the parameters, before any sphere is placed (above 0.64, no random packing).
  EXPECT_NE(o.err.find("of the box's volume\n  allowed: at most 0.64 (random close packing)"), std::string::npos) << o.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "full_output"));
}

TEST(GravitySchedule, AFreeSphereFollowsTheIntegratedSchedule) {
  // g = -20 until 10 ms, a ramp to -10 at 20 ms, then -10 until 30 ms: v = -(0.2 + 0.15 + 0.1).
  TempDir dir("packing");
  json c = contact_case({{{"position", {0, 0, 1}}, {"diameter", Glass::diameter}, {"material", "glass"}}}, 0.5, 0.5,
                        {{"type", "none"}}, 0.03);
  c["run"]["dem"] = {{"time_step", 1e-5}};
  c["controllers"] = {{{"type", "gravity_schedule"},
                       {"points",
                        {{{"time", 0.01}, {"gravity", {0, 0, -20}}}, {{"time", 0.02}, {"gravity", {0, 0, -10}}}}}}};
  c["probes"][0]["every"] = 0.03;
  const Trace t = read_trace(run_case(dir, "gravity", c) / "trace.csv", 0);
  // Gravity is set at the start of each step: over the ramp that lags by half a step of its
  // slope, dt/2 * 1000 m/s^3 * 10 ms = 5e-5 m/s, well inside 1e-4.
  EXPECT_NEAR(t.vz.back(), -0.45, 1e-4);
}

TEST(StopAtRest, ARunEndsOnceTheBedHasComeToRest) {
  // 27 spheres dropped 0.5 mm onto the floor, e = 0.5: at rest within ~0.1 s of the 1 s asked.
  json c = contact_case(json::array(), 0.5, 0.5, {{"type", "hertz_mindlin"}}, 1.0);
  c["sources"] = {{{"type", "lattice"}, {"material", "glass"}, {"diameter", Glass::diameter}, {"counts", {3, 3, 3}},
                   {"lower", {0, 0, 0.0005}}}};
  c["walls"] = floor_wall();
  c["run"]["gravity"] = {0, 0, -9.81};
  c["run"]["dem"] = {{"rayleigh_fraction", 0.2}};
  c["run"]["stop"] = {{"kinetic_energy_per_particle", 1e-13}, {"after", 0.005}};
  c["probes"] = json::array();
  c["writers"] = {{{"type", "time_series"}, {"every", 1e-3}}};
  TempDir dir("packing");
  const auto out = run_case(dir, "rest", c);
  const auto derived = json::parse(read_file(out / "resolved.json"))["provenance"]["derived"];
  EXPECT_TRUE(derived["stopped_at_rest"].get<bool>());
  EXPECT_LT(derived["end_time_s"].get<double>(), 0.5);
  EXPECT_GT(derived["end_time_s"].get<double>(), 0.005);
  // A mean kinetic energy of 1e-13 J is a speed of about 0.4 mm/s for these 1.3 mg spheres.
  const Csv series(out / "time_series.csv");
  const double last = series.column("kinetic_translational_J").back() + series.column("kinetic_rotational_J").back();
  EXPECT_LT(last / 27, 1e-12);
}

TEST(FrictionSchedule, FrictionSwitchedOnMidwayStartsTheSlipToRoll) {
  // A sphere slides at u0 on a frictionless floor; at 40 ms friction becomes 0.3 (over 1 ms):
  // from then on it is the slip-to-roll case, rolling at 5/7 u0 about 2 u0/(7 mu g) = 97 ms later.
  const double u0 = 1.0, mu = 0.3, g = 9.81;
  const double k = 4.0 / 3.0 * Glass::e_star() * std::sqrt(Glass::radius);
  const double rest = std::pow(Glass::mass() * g / k, 2.0 / 3.0);
  json c = contact_case({{{"position", {0, 0, Glass::radius - rest}}, {"diameter", Glass::diameter},
                          {"material", "glass"}, {"velocity", {u0, 0, 0}}}},
                        0.5, 0.0, {{"type", "hertz_mindlin"}}, 0.2);
  c["walls"] = floor_wall();
  c["run"]["gravity"] = {0, 0, -g};
  c["run"]["dem"] = {{"rayleigh_fraction", 0.2}};
  c["controllers"] = {{{"type", "friction_schedule"}, {"material", "glass"},
                       {"points", {{{"time", 0.04}, {"friction", 0.0}}, {{"time", 0.041}, {"friction", mu}}}}}};
  c["probes"][0]["every"] = 0.005;
  TempDir dir("packing");
  const Trace t = read_trace(run_case(dir, "schedule", c) / "trace.csv", 0);
  for (std::size_t q = 0; q < t.t.size(); ++q) {
    if (t.t[q] < 0.04) {
      EXPECT_NEAR(t.vx[q], u0, 1e-9) << "frictionless until 40 ms, at " << t.t[q];
    }
  }
  // Rolling from about 0.04 + 0.097 s: by 0.2 s the sphere rolls at 5/7 u0 (0.5 %, as in SlipToRoll).
  EXPECT_NEAR(t.vx.back(), 5 * u0 / 7, 5e-3 * 5 * u0 / 7);
  EXPECT_NEAR(t.wy.back() * Glass::radius, t.vx.back(), 1e-3 * u0);
}

TEST(LammpsData, AWrittenBedReadsBackExactly) {
  TempDir dir("packing");
  json c = random_bed(100, 9);
  c["sources"][0]["velocity_spread"] = 0.1;
  c["writers"] = {{{"type", "lammps_data"}, {"every", 1.0}, {"at_end", false}}};  // the state at t = 0
  const auto first = run_case(dir, "first", c);
  json again = random_bed(100, 9);
  again["sources"] = {{{"type", "lammps_data"}, {"file", "first/particles.data"}, {"material", "glass"}}};
  const auto second = run_case(dir, "second", again);
  const Csv a(first / "trace.csv"), b(second / "trace.csv");
  // Written with 17 significant digits, the doubles come back exactly: the second run starts
  // from the first's state at t = 0.
  ASSERT_EQ(a.rows(), 100u);
  for (const char* column : {"x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "radius_m"})
    EXPECT_EQ(a.column(column), b.column(column)) << column;
}

TEST(LammpsData, KeepBelowTrimsTheBedToAHeight) {
  TempDir dir("packing");
  json c = random_bed(300, 5);
  c["writers"] = {{{"type", "lammps_data"}, {"every", 1.0}, {"at_end", false}, {"keep_below", 0.004}}};
  const auto out = run_case(dir, "trim", c);
  const Csv trace(out / "trace.csv");
  std::size_t below = 0;
  for (double z : trace.column("z_m")) below += z < 0.004;
  json again = random_bed(1, 1);
  again["sources"] = {{{"type", "lammps_data"}, {"file", "trim/particles.data"}, {"material", "glass"}}};
  const Csv trimmed(run_case(dir, "again", again) / "trace.csv");
  EXPECT_GT(below, 50u);
  EXPECT_EQ(trimmed.rows(), below);  // exactly the spheres whose centres lie below 4 mm
  for (double z : trimmed.column("z_m")) EXPECT_LT(z, 0.004);
}

TEST(CsvSource, ReadsNamedColumnsInAnyOrder) {
  TempDir dir("packing");
  std::ofstream(dir.path() / "spheres.csv") << "id,diameter,z,y,x,vz\n1,0.001,0.002,0.003,0.004,-0.5\n2,0.0012,0.005,0.003,0.004,0\n";
  json c = contact_case(json::array(), 0.5, 0.5, {{"type", "none"}}, 1e-9);
  c["run"]["dem"] = {{"time_step", 1e-9}};
  c["sources"] = {{{"type", "csv"}, {"file", "spheres.csv"}, {"material", "glass"}}};
  c["probes"][0]["every"] = 1.0;
  const Csv t(run_case(dir, "csv", c) / "trace.csv");
  EXPECT_EQ(t.column("x_m"), (std::vector<double>{0.004, 0.004}));
  EXPECT_EQ(t.column("z_m"), (std::vector<double>{0.002, 0.005}));
  EXPECT_EQ(t.column("radius_m"), (std::vector<double>{0.0005, 0.0006}));
  EXPECT_EQ(t.column("vz_m_s"), (std::vector<double>{-0.5, 0.0}));
}

}  // namespace
}  // namespace quicksand::test
