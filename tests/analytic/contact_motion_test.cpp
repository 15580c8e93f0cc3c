// Tangential mechanics and many-body checks through the CLI: oblique impact in gross sliding,
// slip-to-roll on a rough plane, energy conservation in a periodic box, and neighbour-list
// rebuilds of a resting bed (docs/theory.md §2.6).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

using nlohmann::json;

const json hertz = {{"type", "hertz_mindlin"}};

TEST(ObliqueImpact, GrossSlidingReboundMatchesImpulseTheory) {
  // v_n = 0.2, v_t = 1, mu = 0.3, e = 0.5: v_ct = 1 >= 3.5 mu (1+e) v_n = 0.315, sliding throughout.
  const double vn = 0.2, vt = 1.0, mu = 0.3, e = 0.5;
  TempDir dir("analytic");
  const json particles = {{{"position", {0, 0, 0.000501}}, {"diameter", Glass::diameter}, {"material", "glass"},
                           {"velocity", {vt, 0, -vn}}}};
  json c = contact_case(particles, e, mu, hertz, 3e-4);
  c["walls"] = floor_wall();
  c["probes"][0]["every"] = 1e-4;
  const auto out = run_case(dir, "oblique", c);
  const Trace a = read_trace(out / "trace.csv", 0);
  // Friction mu F_n acts all through the contact: impulse mu (1 + e) m v_n. The only departures
  // are the first steps of the tangential spring before it reaches the cap: 1 % covers them.
  EXPECT_NEAR(a.vz.back(), e * vn, 0.01 * e * vn);
  EXPECT_NEAR(a.vx.back(), vt - mu * (1 + e) * vn, 0.01 * (mu * (1 + e) * vn));
  EXPECT_NEAR(a.wy.back(), 2.5 * mu * (1 + e) * vn / Glass::radius, 0.01 * 2.5 * mu * (1 + e) * vn / Glass::radius);
}

TEST(MovingWall, ElasticWallMovingUpLaunchesARestingSphereAtTwiceItsSpeed) {
  // A wall rising at u hits a sphere at rest: in the wall's frame the sphere comes in at u and
  // leaves at e u, so it leaves at (1 + e) u; with e = 1, 2 u. The wall does not slow down.
  const double u = 0.5;
  TempDir dir("analytic");
  const json particles = {{{"position", {0, 0, 0.000505}}, {"diameter", Glass::diameter}, {"material", "glass"}}};
  json c = contact_case(particles, 1.0, 0.0, hertz, 2e-4);
  c["walls"] = floor_wall();
  c["walls"][0]["velocity"] = {0, 0, u};
  c["probes"][0]["every"] = 1e-4;
  const auto out = run_case(dir, "lift", c);
  const Trace a = read_trace(out / "trace.csv", 0);
  EXPECT_NEAR(a.vz.back(), 2 * u, 1e-3 * u);  // elastic Hertz contact: only integration error
}

TEST(SlipToRoll, SlidingSphereRollsFromTwoSeventhsAtFiveSevenths) {
  const double u0 = 1.0, mu = 0.3, g = 9.81;
  // Start at the static overlap (m g / k)^(2/3) so that the sphere does not bounce.
  const double k = 4.0 / 3.0 * Glass::e_star() * std::sqrt(Glass::radius);
  const double rest = std::pow(Glass::mass() * g / k, 2.0 / 3.0);
  TempDir dir("analytic");
  const json particles = {{{"position", {0, 0, Glass::radius - rest}}, {"diameter", Glass::diameter},
                           {"material", "glass"}, {"velocity", {u0, 0, 0}}}};
  json c = contact_case(particles, 0.5, mu, hertz, 0.15);
  c["walls"] = floor_wall();
  c["run"]["gravity"] = {0, 0, -g};
  c["run"]["dem"] = {{"rayleigh_fraction", 0.2}};
  c["probes"][0]["every"] = 5e-4;
  const auto out = run_case(dir, "roll", c);
  const Trace a = read_trace(out / "trace.csv", 0);
  // Rolling begins at t = 2 u0 / (7 mu g) with v = 5 u0 / 7 (no slip: v = w R).
  const double onset = 2 * u0 / (7 * mu * g);
  double measured_onset = -1;
  for (std::size_t k2 = 0; k2 < a.t.size(); ++k2)
    if (measured_onset < 0 && a.vx[k2] - a.wy[k2] * Glass::radius < 1e-3 * u0) measured_onset = a.t[k2];
  // Sampled every 0.5 ms, and the slip speed falls linearly at 3.5 mu g: two samples.
  EXPECT_NEAR(measured_onset, onset, 2 * 5e-4);
  EXPECT_NEAR(a.vx.back(), 5 * u0 / 7, 5e-3 * 5 * u0 / 7);  // rolling keeps it (no rolling resistance)
  EXPECT_NEAR(a.wy.back() * Glass::radius, a.vx.back(), 1e-3 * u0);
}

TEST(RollingResistance, ConstantTorqueDeceleratesARollingSphereAtFiveSeventhsMuRG) {
  // Torque mu_r R m g against rolling without slip: m a = -(mu_r R m g / R) / (1 + 2/5), so
  // a = -5/7 mu_r g, until the sphere stops (t = 1.43 s here).
  const double v0 = 0.1, mu_r = 0.01, g = 9.81;
  const double k = 4.0 / 3.0 * Glass::e_star() * std::sqrt(Glass::radius);
  const double rest = std::pow(Glass::mass() * g / k, 2.0 / 3.0);
  TempDir dir("analytic");
  const json particles = {{{"position", {0, 0, Glass::radius - rest}}, {"diameter", Glass::diameter},
                           {"material", "glass"}, {"velocity", {v0, 0, 0}}, {"angular_velocity", {0, v0 / Glass::radius, 0}}}};
  json c = contact_case(particles, 0.5, 0.5, {{"type", "hertz_mindlin"}, {"rolling_resistance", "constant_torque"}}, 0.5);
  c["materials"]["glass"]["rolling_friction"] = mu_r;
  c["walls"] = floor_wall();
  c["run"]["gravity"] = {0, 0, -g};
  c["run"]["dem"] = {{"rayleigh_fraction", 0.2}};
  c["probes"][0]["every"] = 0.05;
  const auto out = run_case(dir, "rolling", c);
  const Trace a = read_trace(out / "trace.csv", 0);
  // The normal force carries the weight to within the small bounce of the start: 1 %.
  for (std::size_t q = 1; q < a.t.size(); ++q)
    EXPECT_NEAR(a.vx[q], v0 - 5.0 / 7.0 * mu_r * g * a.t[q], 0.01 * 5.0 / 7.0 * mu_r * g * a.t[q]) << a.t[q];
  EXPECT_NEAR(a.wy.back() * Glass::radius, a.vx.back(), 1e-3 * v0);  // still rolling, not sliding
}

double total_energy(const std::filesystem::path& out, std::size_t row) {
  const Csv csv(out / "energy.csv");
  return csv.column("total_J").at(row);
}

TEST(PeriodicBox, ElasticFrictionlessCollisionsConserveEnergy) {
  // 27 spheres, jittered lattice in a 4.5 mm box periodic in x, y and z, random velocities of up
  // to 0.5 m/s: about ten collisions per sphere in 10 ms, many across the periodic faces.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-1e-4, 1e-4), speed(-0.5, 0.5);
  json particles = json::array();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        particles.push_back({{"position", {0.00075 + 0.0015 * i + jitter(rng), 0.00075 + 0.0015 * j + jitter(rng),
                                           0.00075 + 0.0015 * k + jitter(rng)}},
                             {"diameter", Glass::diameter},
                             {"material", "glass"},
                             {"velocity", {speed(rng), speed(rng), speed(rng)}}});
  json c = contact_case(particles, 1.0, 0.0, hertz, 0.01);
  c["domain"] = {{"lower", {0, 0, 0}}, {"upper", {0.0045, 0.0045, 0.0045}}, {"periodic", {true, true, true}}};
  c["run"]["dem"] = {{"rayleigh_fraction", 0.05}};
  c["probes"] = {{{"type", "template_energy"}, {"every", 0.01}}, {{"type", "particle_trace"}, {"every", 0.01}}};
  TempDir dir("analytic");
  const auto out = run_case(dir, "box", c);
  int changed = 0;  // the spheres did collide: most velocities changed
  for (int tag = 0; tag < 27; ++tag) {
    const Trace t = read_trace(out / "trace.csv", tag);
    changed += std::abs(t.vx.back() - t.vx.front()) > 1e-3;
  }
  EXPECT_GT(changed, 20);
  const double e0 = total_energy(out, 0), e1 = total_energy(out, 1);
  const auto resolved = json::parse(read_file(out / "resolved.json"));
  EXPECT_GT(resolved["provenance"]["derived"]["neighbour_builds"].get<int>(), 3);  // particles moved and wrapped
  // Velocity Verlet is symplectic: the energy lost or gained in a collision resolved by ~70
  // steps is of order (dt/t_c)^2 = 2e-4 of its kinetic energy, and does not accumulate.
  EXPECT_NEAR(e1, e0, 1e-3 * e0);
}

TEST(RestingBed, RebuildsItsNeighbourListsLessThanOncePerHundredSteps) {
  // 6 x 6 x 6 touching spheres resting on the floor under gravity.
  json c = contact_case(json::array(), 0.5, 0.5, hertz, 0.02);
  c["sources"] = {{{"type", "lattice"}, {"material", "glass"}, {"diameter", Glass::diameter}, {"counts", {6, 6, 6}}}};
  c["walls"] = floor_wall();
  c["run"]["gravity"] = {0, 0, -9.81};
  c["run"]["dem"] = {{"rayleigh_fraction", 0.2}};
  c["probes"] = json::array();
  TempDir dir("analytic");
  const auto out = run_case(dir, "bed", c);
  const auto derived = json::parse(read_file(out / "resolved.json"))["provenance"]["derived"];
  const double steps = derived["fluid_steps"].get<double>() * derived["dem_substeps"].get<double>();
  EXPECT_GT(steps, 5000);
  EXPECT_LT(derived["neighbour_builds"].get<double>(), steps / 100);
}

}  // namespace
}  // namespace quicksand::test
