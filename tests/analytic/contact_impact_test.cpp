// Normal impacts through the CLI against Hertz theory and the restitution relations of
// physics.md sections 2.2 and 2.4. Every case: d = 1 mm glass, E = 100 MPa, DEM step 0.02 of the
// Rayleigh time (about 150 steps per contact), sampled every step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

using nlohmann::json;

const json hertz = {{"type", "hertz_mindlin"}};

struct HertzPrediction {
  double overlap, force, duration;
};

// physics.md 2.2: delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), F_max = k delta_max^(3/2),
// t_c = 2.94328 delta_max / v.
HertzPrediction hertz_theory(double m_eff, double r_eff, double e_star, double v) {
  const double d = std::pow(15 * m_eff * v * v / (16 * e_star * std::sqrt(r_eff)), 0.4);
  return {d, 4.0 / 3.0 * e_star * std::sqrt(r_eff) * std::pow(d, 1.5), 2.94328 * d / v};
}

struct Measured {
  double overlap = 0, force = 0, duration = 0, dt = 0;
};

Measured measure(const Trace& a, const std::vector<double>& overlap, double dt) {
  Measured m;
  m.dt = dt;
  for (std::size_t k = 0; k < a.t.size(); ++k) {
    m.overlap = std::max(m.overlap, overlap[k]);
    const double f = std::hypot(a.fx[k], a.fz[k]);
    m.force = std::max(m.force, f);
    if (f > 0) m.duration += dt;
  }
  return m;
}

// The sampled peak of a smooth maximum resolved by ~150 steps lies within (pi/150)^2/8 = 5e-5 of
// it and velocity Verlet's error is of the same order: 0.3 % bounds both with margin. The duration
// counts steps with a force, so it is known to one step at each end: two steps.
void expect_hertz(const Measured& m, const HertzPrediction& p) {
  EXPECT_NEAR(m.overlap, p.overlap, 3e-3 * p.overlap);
  EXPECT_NEAR(m.force, p.force, 3e-3 * p.force);
  EXPECT_NEAR(m.duration, p.duration, 2 * m.dt);
}

TEST(HertzImpact, ParticleParticleMatchesHertzTheory) {
  TempDir dir("analytic");
  const json particles = {
      {{"position", {-0.000526, 0, 0}}, {"diameter", Glass::diameter}, {"material", "glass"}, {"velocity", {0.5, 0, 0}}},
      {{"position", {0.000526, 0, 0}}, {"diameter", Glass::diameter}, {"material", "glass"}, {"velocity", {-0.5, 0, 0}}}};
  const auto out = run_case(dir, "pp", contact_case(particles, 1.0, 0.0, hertz, 1.5e-4));
  const Trace a = read_trace(out / "trace.csv", 0), b = read_trace(out / "trace.csv", 1);
  std::vector<double> overlap;
  for (std::size_t k = 0; k < a.t.size(); ++k) overlap.push_back(Glass::diameter - (b.x[k] - a.x[k]));
  const auto m = measure(a, overlap, dem_time_step(out));
  expect_hertz(m, hertz_theory(Glass::mass() / 2, Glass::radius / 2, Glass::e_star(), 1.0));
  EXPECT_NEAR(a.vx.back(), -0.5, 1e-4);  // e = 1: the elastic rebound
}

TEST(HertzImpact, ParticleWallMatchesHertzTheory) {
  TempDir dir("analytic");
  const json particles = {{{"position", {0, 0, 0.000502}}, {"diameter", Glass::diameter}, {"material", "glass"},
                           {"velocity", {0, 0, -1.0}}}};
  json c = contact_case(particles, 1.0, 0.0, hertz, 1.2e-4);
  c["walls"] = floor_wall();
  const auto out = run_case(dir, "pw", c);
  const Trace a = read_trace(out / "trace.csv", 0);
  std::vector<double> overlap;
  for (double z : a.z) overlap.push_back(Glass::radius - z);
  const auto m = measure(a, overlap, dem_time_step(out));
  // Sphere on a fixed plane of the same material: m* = m, R* = R, E* unchanged.
  expect_hertz(m, hertz_theory(Glass::mass(), Glass::radius, Glass::e_star(), 1.0));
}

// Rebound ratio of a sphere dropped on the floor at 1 m/s with restitution e and damping `form`.
// The dashpot acts on the half-step velocity of velocity Verlet, a lag of first order in dt that
// lowers the rebound of strongly damped contacts: e = 0.1 rebounds at about 0.082 with 0.2
// Rayleigh times per step (some 18 steps per elastic contact), 0.098-0.099 with 0.02 and
// 0.0996-0.0998 with 0.005 (depending on where the first contact step falls). These checks are of
// the damping law, so they resolve the contact: 0.005 Rayleigh times (~700 steps per contact).
double rebound(const std::string& form, double e) {
  TempDir dir("analytic");
  const json particles = {{{"position", {0, 0, 0.000502}}, {"diameter", Glass::diameter}, {"material", "glass"},
                           {"velocity", {0, 0, -1.0}}}};
  json c = contact_case(particles, e, 0.0, {{"type", "hertz_mindlin"}, {"damping", form}}, 1.2e-4);
  c["walls"] = floor_wall();
  c["run"]["dem"] = {{"rayleigh_fraction", 0.005}};
  c["probes"][0]["every"] = 1e-4;  // the start and the end are enough
  const auto out = run_case(dir, "e", c);
  return read_trace(out / "trace.csv", 0).vz.back() / 1.0;
}

TEST(Restitution, DefaultDampingReboundsWithTheGivenRestitution) {
  // conventions.md: within 1 % for e from 0.1 to 0.99 with the force clipped.
  for (double e : {0.1, 0.3, 0.5, 0.7, 0.9, 0.99}) EXPECT_NEAR(rebound("restitution", e), e, 0.01 * e) << e;
}

TEST(Restitution, TsujiFormReboundsAsTabulated) {
  // physics.md 2.4, force clipped: quoted to three digits, so half a unit of the last digit plus
  // the 0.1 % of the time integration.
  const std::pair<double, double> table[] = {{0.1, 0.253}, {0.5, 0.550}, {0.9, 0.902}};
  for (auto [in, out] : table) EXPECT_NEAR(rebound("tsuji", in), out, 0.0005 + 1e-3 * out) << in;
}

TEST(Restitution, MfixFormReboundsAsTabulated) {
  const std::pair<double, double> table[] = {{0.2, 0.358}, {0.5, 0.582}, {0.8, 0.826}, {0.9, 0.912}, {0.98, 0.982}};
  for (auto [in, out] : table) EXPECT_NEAR(rebound("mfix", in), out, 0.0005 + 1e-3 * out) << in;
}

TEST(LinearSpringDashpot, ElasticImpactLastsHalfAPeriod) {
  TempDir dir("analytic");
  const double kn = 1000;  // N/m
  const json particles = {{{"position", {0, 0, 0.000502}}, {"diameter", Glass::diameter}, {"material", "glass"},
                           {"velocity", {0, 0, -1.0}}}};
  json c = contact_case(particles, 1.0, 0.0, {{"type", "linear_spring_dashpot"}, {"normal_stiffness", kn}}, 2e-4);
  c["walls"] = floor_wall();
  c["run"]["dem"] = {{"time_step", 5e-7}};
  const auto out = run_case(dir, "lsd", c);
  const Trace a = read_trace(out / "trace.csv", 0);
  std::vector<double> overlap;
  for (double z : a.z) overlap.push_back(Glass::radius - z);
  const auto m = measure(a, overlap, 5e-7);
  // Harmonic contact: t_c = pi sqrt(m/k), delta_max = v sqrt(m/k), F_max = k delta_max (~230 steps).
  const double period = std::sqrt(Glass::mass() / kn);
  EXPECT_NEAR(m.duration, std::numbers::pi * period, 2 * 5e-7);
  EXPECT_NEAR(m.overlap, 1.0 * period, 3e-3 * period);
  EXPECT_NEAR(m.force, kn * period, 3e-3 * kn * period);
  EXPECT_NEAR(a.vz.back(), 1.0, 1e-3);
}

}  // namespace
}  // namespace quicksand::test
