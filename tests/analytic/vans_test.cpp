// The volume-averaged incompressible solver (fluid.vans_incompressible) against closed-form
// answers, each case run through the CLI: a sphere settling to its terminal velocity, a frozen
// bed under an imposed pressure drop (Ergun), the Darcy limit against darcy_compressible, and the
// momentum audit (the drag the particles receive is what the fluid loses).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using std::numbers::pi;

// One 1 mm glass sphere released at rest in water, in a closed box (undrained top) of 0.2 x 0.2
// x 0.4 m with 5 cm cells (16 columns of 8 cells): terminal after ~0.3 s (Stokes time 0.14 s).
json settling_case(const std::string& drag) {
  return {{"run",
           {{"duration", 0.6},
            {"dem", {{"time_step", 1e-4}}},
            {"fluid", {{"time_step", 1e-3}, {"adaptive", false}}},
            {"output", {{"progress", "none"}}}}},
          {"domain", {{"lower", {0, 0, 0}}, {"upper", {0.2, 0.2, 0.4}}, {"periodic", {true, true, false}}}},
          {"materials", {{"glass", {{"density", 2500}, {"youngs_modulus", 1e8}, {"poisson_ratio", 0.23}}}}},
          {"sources",
           {{{"type", "list"},
             {"particles", {{{"position", {0.025, 0.025, 0.35}}, {"diameter", 1e-3}, {"material", "glass"}}}}}}},
          {"grid", {{"cell_size", 0.05}, {"bottom", {{"z", 0}}}, {"top", {{"z", 0.4}}}}},
          {"fluid", {{"type", "vans_incompressible"}, {"top", "undrained"}}},
          {"drag", {{"type", drag}}},
          {"coupling", {{"type", "centroid"}}},
          {"probes", {{{"type", "particle_trace"}, {"every", 0.05}}}}};
}

void check_settling(const std::string& drag, double terminal) {
  TempDir dir("vans");
  const auto out = run_case(dir, "settle", settling_case(drag));
  const Trace t = read_trace(out / "trace.csv", 0);
  ASSERT_GE(t.vz.size(), 12u);
  // docs/theory.md §4.5 gives 5 figures; the fluid in the sphere's 5 cm cell gains at most
  // F t / (rho V_cell) = 4e-5 m/s in 0.6 s (3e-4 of u_t): 1e-3. Measured with Schiller-Naumann:
  // 0.145953 against 0.14595.
  EXPECT_NEAR(-t.vz.back(), terminal, 1e-3 * terminal);
  EXPECT_NEAR(t.vz.back(), t.vz[t.vz.size() - 3], 1e-4 * terminal) << "still accelerating";
  const Csv audit(out / "fluid_audit.csv");
  const auto given = audit.column("drag_on_particles_z_N"), lost = audit.column("drag_lost_by_fluid_z_N");
  const double weight = pi / 6 * 1e-9 * 1500 * 9.81;  // the buoyant weight the drag carries at u_t
  for (std::size_t r = 0; r < audit.rows(); ++r) EXPECT_NEAR(given[r], lost[r], 1e-9 * weight) << "row " << r;
  EXPECT_NEAR(given.back(), weight, 1e-3 * weight);
}

TEST(SettlingSphere, SchillerNaumannTerminalVelocity) { check_settling("schiller_naumann", 0.14595); }
// MFIX's Syamlal-O'Brien uses Dalla Valle's C_D at eps = 1 (docs/theory.md §4.5).
TEST(SettlingSphere, SyamlalOBrienTerminalVelocityIsDallaValles) { check_settling("syamlal_obrien", 0.13410); }

// A frozen simple-cubic lattice of 1 mm spheres (porosity 1 - pi/6) filling 4 x 4 x 20 cells of
// 1 mm between fixed bounds, the base held at p_base, the top drained.
json bed_case(double duration, const json& fluid, double viscosity) {
  json c = {{"run",
             {{"duration", duration},
              {"dem", {{"time_step", 1e-4}}},
              {"fluid", {{"time_step", 1e-4}, {"adaptive", false}, {"audit_every", duration / 20}}},
              {"gravity", {0, 0, 0}},
              {"output", {{"progress", "none"}}}}},
            {"domain", {{"lower", {0, 0, 0}}, {"upper", {0.004, 0.004, 0.02}}, {"periodic", {true, true, false}}}},
            {"materials", {{"glass", {{"density", 2500}, {"youngs_modulus", 1e8}, {"poisson_ratio", 0.23}}}}},
            {"sources", {{{"type", "lattice"}, {"material", "glass"}, {"diameter", 1e-3}, {"counts", {4, 4, 20}}, {"frozen", true}}}},
            {"grid", {{"cell_size", 1e-3}, {"bottom", {{"z", 0}}}, {"top", {{"z", 0.02}}}}},
            {"fluid", fluid},
            {"drag", {{"type", "gidaspow"}}},
            {"coupling", {{"type", "centroid"}}},
            {"writers", {{{"type", "fluid_profiles"}, {"every", duration / 10}}}}};
  c["fluid"]["viscosity"] = viscosity;
  return c;
}

TEST(ErgunBed, SteadyFlowMatchesErgunForGidaspow) {
  // Gidaspow's dense branch is Ergun's equation: -dP/dz = 150 mu (1-n)^2 U/(n^3 d^2) +
  // 1.75 rho (1-n) U^2/(n^3 d) (docs/theory.md §5), U the superficial velocity. 1000 Pa over 20 mm.
  const double n = 1 - pi / 6, d = 1e-3, mu = 1e-3, rho = 1000, gradient = 1000 / 0.02;
  const double a = 150 * mu * (1 - n) * (1 - n) / (n * n * n * d * d), b = 1.75 * rho * (1 - n) / (n * n * n * d);
  const double expected = (-a + std::sqrt(a * a + 4 * b * gradient)) / (2 * b);  // 0.0576 m/s, Re ~ 120
  TempDir dir("vans");
  const auto out = run_case(dir, "ergun",
                            bed_case(0.05, {{"type", "vans_incompressible"}, {"base_pressure", {{"type", "constant"}, {"value", 1000}}}}, mu));
  const Csv audit(out / "fluid_audit.csv");
  const double superficial = audit.column("base_inflow_m3_s").back() / (0.004 * 0.004);
  // The flow has relaxed (rho eps / beta ~ 3 ms, 50 ms run: e^-16), the drag uses the slip of
  // the previous step (steady: the same) and no shear acts at the open bounds: 1e-8 (measured
  // 2e-11; 3.2e-4 when the bounds were no-slip for w).
  EXPECT_NEAR(superficial, expected, 1e-8 * expected);
  const auto given = audit.column("drag_on_particles_z_N"), lost = audit.column("drag_lost_by_fluid_z_N");
  for (std::size_t r = 0; r < audit.rows(); ++r) EXPECT_NEAR(given[r], lost[r], 1e-9 * std::abs(given.back())) << "row " << r;
  // The particles carry the pressure drop: drag plus -V grad p over the bed is 1000 Pa x A.
  EXPECT_NEAR(audit.column("particle_force_z_N").back(), 1000 * 0.004 * 0.004, 2e-3 * 1000 * 0.004 * 0.004);
}

TEST(DarcyLimit, BasalRampGivesDarcyCompressiblesIncompressibleAnswer) {
  // A viscous fluid (0.1 Pa s, Re ~ 1e-3: Ergun's inertial term is 0.2 % of the viscous one),
  // the base ramped at 1 kPa/s under a drained top. darcy_compressible without compressibility
  // and with Gidaspow's slow-flow permeability solves the same quasi-static problem; the VANS
  // flow lags by its relaxation time rho eps / beta (6e-5 s, 0.6 % of 10 ms) and carries
  // Ergun's inertial term: the flux agrees within 1 % from 10 ms on (measured 0.7 % at 10 ms,
  // falling as 1/t), the pressure within 0.1 % of p_base.
  const json ramp = {{"type", "ramp"}, {"rate", 1000}};
  TempDir dir("vans");
  const auto vans = run_case(dir, "vans", bed_case(0.05, {{"type", "vans_incompressible"}, {"base_pressure", ramp}}, 0.1));
  const auto darcy = run_case(dir, "darcy",
                              bed_case(0.05, {{"type", "darcy_compressible"}, {"compressibility", 0}, {"permeability", "drag_law"},
                                              {"base_pressure", ramp}}, 0.1));
  const Csv av(vans / "fluid_audit.csv"), ad(darcy / "fluid_audit.csv");
  ASSERT_EQ(av.rows(), ad.rows());
  const auto tv = av.column("time_s"), qv = av.column("base_inflow_m3_s"), qd = ad.column("base_inflow_m3_s");
  for (std::size_t r = 0; r < av.rows(); ++r)
    if (tv[r] >= 0.01) {
      EXPECT_NEAR(qv[r], qd[r], 0.01 * std::abs(qd[r])) << "t = " << tv[r];
    }
  const Csv pv(vans / "fluid_profiles.csv"), pd(darcy / "fluid_profiles.csv");
  const auto t = pv.column("time_s"), p1 = pv.column("pressure_Pa"), p2 = pd.column("pressure_Pa");
  ASSERT_EQ(pv.rows(), pd.rows());
  for (std::size_t r = 0; r < pv.rows(); ++r)
    if (t[r] >= 0.01) {
      EXPECT_NEAR(p1[r], p2[r], 1e-3 * 1000 * t[r]) << "row " << r;
    }
}

}  // namespace
}  // namespace quicksand::test
