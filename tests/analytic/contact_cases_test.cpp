// The contact features an independent check needed (issue 15): per-material-pair values, rigid
// walls and restitution 0, each through the CLI against a closed-form answer.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

using nlohmann::json;

// A sphere onto a floor of `floor_material` at 1 m/s, resolved as the restitution checks are
// (0.005 Rayleigh times per step); returns the rebound ratio.
double floor_rebound(json c, const std::string& floor_material) {
  c["walls"] = floor_wall();
  c["walls"][0]["material"] = floor_material;
  c["run"]["dem"] = {{"rayleigh_fraction", 0.005}};
  c["probes"][0]["every"] = 1e-4;
  TempDir dir("analytic");
  return read_trace(run_case(dir, "rebound", c) / "trace.csv", 0).vz.back() / 1.0;
}

const json falling = {{{"position", {0, 0, 0.000502}}, {"diameter", Glass::diameter}, {"material", "glass"},
                       {"velocity", {0, 0, -1.0}}}};

TEST(ContactPairs, APairEntryReplacesTheMixedRestitution) {
  // Glass and steel both have e = 0.9; the pair entry makes glass-steel contacts 0.5, and
  // glass-glass ones keep 0.9. The restitution form rebounds with e within 1 %
  // (docs/conventions.md).
  json c = contact_case(falling, 0.9, 0.0, {{"type", "hertz_mindlin"}}, 1.2e-4);
  c["materials"]["steel"] = c["materials"]["glass"];
  c["contact"]["pairs"] = {{{"materials", {"steel", "glass"}}, {"restitution", 0.5}}};
  EXPECT_NEAR(floor_rebound(c, "glass"), 0.9, 0.009);
  EXPECT_NEAR(floor_rebound(c, "steel"), 0.5, 0.005);
}

TEST(ContactPairs, AnUnknownMaterialInAPairIsRefusedBeforeTheRun) {
  json c = contact_case(falling, 0.9, 0.0, {{"type", "hertz_mindlin"}}, 1.2e-4);
  c["contact"]["pairs"] = {{{"materials", {"glass", "steal"}}, {"friction", 0.1}}};
  TempDir dir("analytic");
  dir.write("case.json", c);
  const Outcome o = run_shell(cli() + " validate case.json", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("/contact/pairs/0/materials/1"), std::string::npos) << o.err;
}

// docs/theory.md §2.2 with m* = m and R* = R.
struct Peak {
  double overlap, force;
};
Peak hertz_peak(double e_star, double v) {
  const double m = Glass::mass(), r = Glass::radius;
  const double d = std::pow(15 * m * v * v / (16 * e_star * std::sqrt(r)), 0.4);
  return {d, 4.0 / 3.0 * e_star * std::sqrt(r) * std::pow(d, 1.5)};
}

TEST(RigidWall, TheParticlesComplianceAloneSetsTheHertzContact) {
  // Against a rigid floor E* = E/(1 - nu^2), twice the glass-on-glass value: delta_max falls by
  // 2^(2/5) and F_max rises by 2^(2/5). 0.3 % as in the Hertz impact checks (~150 steps a contact).
  json c = contact_case(falling, 1.0, 0.0, {{"type", "hertz_mindlin"}}, 1.2e-4);
  c["walls"] = floor_wall();
  c["walls"][0]["rigid"] = true;
  TempDir dir("analytic");
  const Trace t = read_trace(run_case(dir, "rigid", c) / "trace.csv", 0);
  double overlap = 0, force = 0;
  for (std::size_t k = 0; k < t.z.size(); ++k) {
    overlap = std::max(overlap, Glass::radius - t.z[k]);
    force = std::max(force, t.fz[k]);
  }
  const Peak p = hertz_peak(Glass::youngs / (1 - Glass::poisson * Glass::poisson), 1.0);
  EXPECT_NEAR(overlap, p.overlap, 3e-3 * p.overlap);
  EXPECT_NEAR(force, p.force, 3e-3 * p.force);
  EXPECT_NEAR(t.vz.back(), 1.0, 1e-4);  // elastic
}

TEST(ZeroRestitution, CriticallyDampedLinearContactReboundsAtExpMinusTwo) {
  // e = 0: eta = 2 sqrt(m k), critical damping. Overlap x = v t exp(-w t); the clipped force
  // m v w exp(-w t)(2 - w t) reaches 0 at w t = 2, when the sphere leaves at v exp(-2) = 0.13534 v.
  // At 1/400 of 1/w per step the end falls within a step of w t = 2: 0.3 %.
  const double kn = 1000, w = std::sqrt(kn / Glass::mass());
  json c = contact_case(falling, 0.0, 0.0, {{"type", "linear_spring_dashpot"}, {"normal_stiffness", kn}}, 2.5e-4);
  c["sources"][0]["particles"][0]["position"] = {0, 0, Glass::radius};
  c["walls"] = floor_wall();
  c["run"]["dem"] = {{"time_step", 1 / (400 * w)}};
  c["probes"][0]["every"] = 1e-4;
  TempDir dir("analytic");
  const double rebound = read_trace(run_case(dir, "critical", c) / "trace.csv", 0).vz.back();
  EXPECT_NEAR(rebound, std::exp(-2.0), 3e-3 * std::exp(-2.0));
}

TEST(ZeroRestitution, TheTrueReboundFormRefusesIt) {
  json c = contact_case(falling, 0.0, 0.0, {{"type", "hertz_mindlin"}}, 1.2e-4);
  c["walls"] = floor_wall();
  TempDir dir("analytic");
  dir.write("case.json", c);
  const Outcome o = run_shell(cli() + " run case.json", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("/contact/damping"), std::string::npos) << o.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "case_output"));
  // Tsuji's form has a finite damping at e = 0 (alpha = sqrt 5) and runs.
  c["contact"]["damping"] = "tsuji";
  dir.write("case.json", c);
  EXPECT_EQ(run_shell(cli() + " run case.json", dir.path()).exit_code, 0);
}

TEST(LinearSpringDashpotStep, NeedsNoElasticConstantsAndStepsAtAFiftiethOfTheContact) {
  // Without youngs_modulus and poisson_ratio, and without /run/dem/time_step: the step is
  // pi sqrt(m*/k_n)/50 with m* = m/2 (two like spheres), exactly as computed here; the elastic
  // rebound of the head-on pair then lasts t_c to 2 steps and returns 1 m/s.
  const double kn = 1000, m = Glass::mass();
  const json pair = {
      {{"position", {-0.000502, 0, 0}}, {"diameter", Glass::diameter}, {"material", "glass"}, {"velocity", {0.5, 0, 0}}},
      {{"position", {0.000502, 0, 0}}, {"diameter", Glass::diameter}, {"material", "glass"}, {"velocity", {-0.5, 0, 0}}}};
  json c = contact_case(pair, 1.0, 0.0, {{"type", "linear_spring_dashpot"}, {"normal_stiffness", kn}}, 1.6e-4);
  c["materials"]["glass"].erase("youngs_modulus");
  c["materials"]["glass"].erase("poisson_ratio");
  c["run"].erase("dem");
  TempDir dir("analytic");
  const auto out = run_case(dir, "lsd_step", c);
  const double contact = std::numbers::pi * std::sqrt(0.5 * m / kn);
  EXPECT_NEAR(dem_time_step(out), contact / 50, 1e-12 * contact);
  EXPECT_NEAR(read_trace(out / "trace.csv", 0).vx.back(), -0.5, 1e-3);
}

TEST(LinearSpringDashpotStep, HertzMindlinRefusesAMaterialWithoutElasticConstants) {
  json c = contact_case(falling, 0.5, 0.0, {{"type", "hertz_mindlin"}}, 1.2e-4);
  c["materials"]["glass"].erase("youngs_modulus");
  TempDir dir("analytic");
  dir.write("case.json", c);
  const Outcome o = run_shell(cli() + " validate case.json", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("/materials/glass"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("youngs_modulus"), std::string::npos) << o.err;
}

}  // namespace
}  // namespace quicksand::test
