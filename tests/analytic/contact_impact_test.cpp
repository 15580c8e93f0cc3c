// Normal impacts through the CLI against Hertz theory and the restitution relations of
// docs/theory.md §2.2 and §2.4. Every case: d = 1 mm glass, E = 100 MPa, DEM step 0.02 of the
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

// docs/theory.md §2.2: delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), F_max = k delta_max^(3/2),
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
// These checks are of the damping law, so they resolve the contact: 0.005 Rayleigh times (~700
// steps per contact).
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
  // docs/conventions.md: within 1 % for e from 0.1 to 0.99 with the force clipped.
  for (double e : {0.1, 0.3, 0.5, 0.7, 0.9, 0.99}) EXPECT_NEAR(rebound("restitution", e), e, 0.01 * e) << e;
}

TEST(Restitution, TsujiFormReboundsAsTabulated) {
  // docs/theory.md §2.4, force clipped: quoted to three digits, so half a unit of the last digit
  // plus the 0.1 % of the time integration.
  const std::pair<double, double> table[] = {{0.1, 0.253}, {0.5, 0.550}, {0.9, 0.902}};
  for (auto [in, out] : table) EXPECT_NEAR(rebound("tsuji", in), out, 0.0005 + 1e-3 * out) << in;
}

TEST(Restitution, MfixFormReboundsAsTabulated) {
  const std::pair<double, double> table[] = {{0.2, 0.358}, {0.5, 0.582}, {0.8, 0.826}, {0.9, 0.912}, {0.98, 0.982}};
  for (auto [in, out] : table) EXPECT_NEAR(rebound("mfix", in), out, 0.0005 + 1e-3 * out) << in;
}

// A damped oscillation that never leaves contact: a sphere resting on the floor under 1000 m/s^2
// (linear spring-dashpot, k_n = 1000 N/m, e = 0.3, static overlap m g / k = 1.3 um) is given
// 1 cm/s upwards at its equilibrium. Exactly, y = z - z_eq = (v0/w_d) exp(-g t) sin(w_d t) with
// g = eta/(2m), w_d = sqrt(k/m - g^2): back at z_eq after two periods. The error there measures the
// phase, which a dashpot that lags by dt/2 shifts at first order in dt. (An impact has a first-
// order error of its own whatever the dashpot sees: the dashpot's jump to eta v_n at the start of
// contact falls inside a step.)
double oscillation_error(double steps_per_period, const std::string& dashpot_velocity) {
  const double kn = 1000, m = Glass::mass(), g = 1000, v0 = 0.01, e = 0.3, pi = std::numbers::pi;
  const double log_e = std::abs(std::log(e));
  const double eta = 2 * std::sqrt(m * kn) * log_e / std::sqrt(pi * pi + log_e * log_e);
  const double period = 2 * pi / std::sqrt(kn / m - eta * eta / (4 * m * m));
  const double z_eq = Glass::radius - m * g / kn;
  TempDir dir("analytic");
  const json particles = {{{"position", {0, 0, z_eq}}, {"diameter", Glass::diameter}, {"material", "glass"},
                           {"velocity", {0, 0, v0}}}};
  json c = contact_case(particles, e, 0.0, {{"type", "linear_spring_dashpot"}, {"normal_stiffness", kn}}, 2 * period);
  c["walls"] = floor_wall();
  c["run"]["gravity"] = {0, 0, -g};
  c["run"]["dem"] = {{"time_step", period / steps_per_period}, {"dashpot_velocity", dashpot_velocity}};
  c["probes"][0]["every"] = period;
  const Trace t = read_trace(run_case(dir, "oscillation", c) / "trace.csv", 0);
  return std::abs(t.z.back() - z_eq) / (v0 * period / (2 * pi));  // relative to the amplitude v0/w
}

struct Convergence {
  double coarse, middle, fine;
  double order() const { return std::log2(coarse / fine) / 2; }
};

Convergence oscillation_errors(const std::string& dashpot_velocity) {
  return {oscillation_error(20, dashpot_velocity), oscillation_error(40, dashpot_velocity),
          oscillation_error(80, dashpot_velocity)};
}

TEST(DampedContact, EndOfStepDashpotIsSecondOrderInTheTimeStep) {
  // Measured: 1.1e-3, 3.2e-4, 8.3e-5 of the amplitude at 20, 40, 80 steps per period (order 1.9).
  const Convergence c = oscillation_errors("end_of_step");
  EXPECT_GT(c.order(), 1.7) << c.coarse << " " << c.middle << " " << c.fine;
}

TEST(DampedContact, HalfStepDashpotIsFirstOrderInTheTimeStep) {
  // Measured: 2.8e-3, 2.0e-3, 1.2e-3 (order 0.6 here, tending to 1 as the second-order part
  // fades), 14 times the end-of-step error at 80 steps per period.
  const Convergence c = oscillation_errors("half_step");
  EXPECT_LT(c.order(), 1.2) << c.coarse << " " << c.middle << " " << c.fine;
  EXPECT_GT(c.fine, 5 * oscillation_error(80, "end_of_step"));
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
