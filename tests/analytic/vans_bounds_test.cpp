// The open bounds of fluid.vans_incompressible, run through the CLI: the base and a drained top
// pass fluid through (zero normal gradient of the velocity, advective flux with the upwind
// value), so an empty periodic column's uniform flow coasts and a frozen bed's particles carry
// the whole pressure drop; one-way coupling; fluid walls in x; and the flux inlet at the base of
// both fluid solvers. Column and bed: 4 x 4 x 20 cells of 1 mm between fixed bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using std::numbers::pi;

constexpr double width = 0.004, height = 0.02, area = width * width, rho = 1000;

// The column, empty unless `bed` (a frozen simple-cubic lattice of 1 mm spheres, one per cell,
// porosity 1 - pi/6), with `fluid` added to a vans_incompressible object.
json column_case(double duration, const json& fluid, bool bed) {
  json c = {{"run",
             {{"duration", duration},
              {"dem", {{"time_step", 1e-4}}},
              {"fluid", {{"time_step", 1e-4}, {"adaptive", false}, {"audit_every", duration / 20}}},
              {"gravity", {0, 0, 0}},
              {"output", {{"progress", "none"}}}}},
            {"domain", {{"lower", {0, 0, 0}}, {"upper", {width, width, height}}, {"periodic", {true, true, false}}}},
            {"materials", {{"glass", {{"density", 2500}, {"youngs_modulus", 1e8}, {"poisson_ratio", 0.23}}}}},
            {"grid", {{"cell_size", 1e-3}, {"bottom", {{"z", 0}}}, {"top", {{"z", height}}}}},
            {"fluid", {{"type", "vans_incompressible"}}},
            {"drag", {{"type", "gidaspow"}}},
            {"coupling", {{"type", "centroid"}}},
            {"writers", {{{"type", "fluid_profiles"}, {"every", duration / 10}}}}};
  if (bed)
    c["sources"] = {{{"type", "lattice"}, {"material", "glass"}, {"diameter", 1e-3}, {"counts", {4, 4, 20}}, {"frozen", true}}};
  c["fluid"].update(fluid);
  return c;
}

// The largest deviation of any layer's fluid_vz (or pressure) from `expected`, over the samples
// from time `from` (s) on.
double worst_deviation(const fs::path& out, const std::string& column, double expected, double from = 0) {
  const Csv csv(out / "fluid_profiles.csv");
  const auto t = csv.column("time_s"), v = csv.column(column);
  double worst = 0;
  for (std::size_t r = 0; r < csv.rows(); ++r)
    if (t[r] >= from) worst = std::max(worst, std::abs(v[r] - expected));
  return worst;
}

TEST(VansOpenBounds, EmptyColumnUpdraftCoasts) {
  // No particles, no walls (periodic in x and y), p = 0 at both ends: nothing acts on a uniform
  // updraft, which must stay uniform. Before the fix the bounds were no-slip for w, a decay of
  // exp(-4 mu t / (rho L dz)) (1 % in 50 ms here), and skipped advection, a pressure offset of
  // about -rho w^2 inside. Round-off: 1e-12 of w, 1e-9 of rho w^2.
  const double w = 0.05;
  TempDir dir("vans_bounds");
  const auto out = run_case(dir, "column", column_case(0.05, {{"initial_velocity", {0, 0, w}}}, false));
  EXPECT_LE(worst_deviation(out, "fluid_vz_m_s", w), 1e-12 * w);
  EXPECT_LE(worst_deviation(out, "pressure_Pa", 0), 1e-9 * rho * w * w);
  EXPECT_NEAR(Csv(out / "fluid_audit.csv").column("base_inflow_m3_s").back(), w * area, 1e-12 * w * area);
}

TEST(VansOpenBounds, FrozenBedParticlesCarryThePressureDrop) {
  // Steady flow through a uniform frozen bed under 1000 Pa, drained top: summed over the domain
  // the fluid's momentum balance leaves only what crosses the bounds, which a uniform through-
  // flow makes zero, so the particles (drag plus -V grad p) carry exactly 1000 Pa x A. Before the
  // fix the no-slip bounds took 5e-4 (water) and 2e-3 (0.1 Pa s) of it. The flow relaxes in
  // rho eps / beta (3 ms in water, 6e-5 s viscous) and the run lasts 0.1 s: 1e-9.
  for (const double viscosity : {1e-3, 0.1}) {
    SCOPED_TRACE("viscosity " + std::to_string(viscosity));
    TempDir dir("vans_bounds");
    const json fluid = {{"viscosity", viscosity}, {"base_pressure", {{"type", "constant"}, {"value", 1000}}}};
    const auto out = run_case(dir, "bed", column_case(0.1, fluid, true));
    const double force = Csv(out / "fluid_audit.csv").column("particle_force_z_N").back();
    EXPECT_NEAR(force / (1000 * area), 1.0, 1e-9);
  }
}

// Ergun's pressure gradient for the superficial velocity U through the simple-cubic bed,
// Pa/m: 150 mu (1-n)^2 U / (n^3 d^2) + 1.75 rho (1-n) U^2 / (n^3 d) (docs/theory.md §5).
double ergun_gradient(double superficial, double viscosity) {
  const double n = 1 - pi / 6, d = 1e-3;
  return 150 * viscosity * (1 - n) * (1 - n) * superficial / (n * n * n * d * d) +
         1.75 * rho * (1 - n) * superficial * superficial / (n * n * n * d);
}

TEST(VansInlet, EmptyColumnCarriesTheInletFluxToTheDrainedTop) {
  // The base velocity ramped at 1 m/s^2 from rest: continuity makes every layer's w = U(t) up
  // to the drained top, the base flux is U A, and accelerating the column takes p_b = rho L
  // dU/dt = 20 Pa (the pressure linear, nothing else acting). Round-off: 1e-12 of U, 1e-9 of
  // p_b (the pressure solve's tolerance is 1e-10).
  const double rate = 1.0, duration = 0.05;
  TempDir dir("vans_bounds");
  const json fluid = {{"base", "inflow"}, {"base_velocity", {{"type", "ramp"}, {"rate", rate}}}};
  const auto out = run_case(dir, "inlet", column_case(duration, fluid, false));
  const Csv profiles(out / "fluid_profiles.csv");
  const auto t = profiles.column("time_s"), w = profiles.column("fluid_vz_m_s");
  for (std::size_t r = 0; r < profiles.rows(); ++r) EXPECT_NEAR(w[r], rate * t[r], 1e-12 * rate * duration) << "row " << r;
  const Csv audit(out / "fluid_audit.csv");
  const auto ta = audit.column("time_s"), q = audit.column("base_inflow_m3_s"), pb = audit.column("base_pressure_Pa");
  for (std::size_t r = 0; r < audit.rows(); ++r) {
    EXPECT_NEAR(q[r], rate * ta[r] * area, 1e-12 * rate * duration * area) << "t = " << ta[r];
    EXPECT_NEAR(pb[r], rho * height * rate, 1e-9 * rho * height * rate) << "t = " << ta[r];
  }
}

TEST(VansInlet, FrozenBedTakesErgunsPressureDropForTheInletFlux) {
  // 0.05 m/s of water into the frozen bed (Re_p = 50, Ergun's inertial term 53 % of the
  // pressure drop): the solved base pressure is Ergun's L dp/dz for it, 804 Pa, and the
  // particles carry p_b A. Gidaspow's dense branch is Ergun's law, the bed uniform and the flow
  // steady after 0.1 s (relaxation 3 ms): 1e-8, the 9 digits fluid_audit.csv writes.
  const double superficial = 0.05, expected = ergun_gradient(superficial, 1e-3) * height;
  TempDir dir("vans_bounds");
  const json fluid = {{"base", "inflow"}, {"base_velocity", {{"type", "constant"}, {"value", superficial}}}};
  const auto out = run_case(dir, "bed", column_case(0.1, fluid, true));
  const Csv audit(out / "fluid_audit.csv");
  EXPECT_NEAR(audit.column("base_pressure_Pa").back(), expected, 1e-8 * expected);
  EXPECT_NEAR(audit.column("base_inflow_m3_s").back(), superficial * area, 1e-12 * superficial * area);
  EXPECT_NEAR(audit.column("particle_force_z_N").back(), expected * area, 1e-8 * expected * area);
}

TEST(VansInlet, AnInflowIntoAnUndrainedBoxIsRefusedAtBase) {
  // An incompressible fluid cannot enter a closed box: refused before the run, at /fluid/base.
  TempDir dir("vans_bounds");
  const json fluid = {{"base", "inflow"}, {"top", "undrained"}};
  dir.write("closed.json", column_case(0.01, fluid, false));
  const Outcome o = run_shell(cli() + " run closed.json --output closed", dir.path());
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find("closed.json at /fluid/base"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("needs a drained top"), std::string::npos) << o.err;
}

TEST(VansOneWay, FrozenBedLeavesTheColumnFlowAndFeelsErgunsDrag) {
  // One-way coupling: the fluid sees porosity 1 and no drag, so the empty column's updraft w
  // coasts through the frozen bed unchanged, and the 320 particles feel the drag law at their
  // porosity 1 - pi/6 and slip w: Ergun's f w = V (150 (1-n) mu / (n d^2) + 1.75 rho w / d) w
  // each (no pressure gradient). The fluid loses nothing. Round-off: 1e-12 of w, 1e-9 of the force.
  const double w = 0.05, n = 1 - pi / 6, d = 1e-3, mu = 1e-3, volume = pi / 6 * d * d * d;
  const double expected = 320 * volume * (150 * (1 - n) * mu / (n * d * d) + 1.75 * rho * w / d) * w;
  TempDir dir("vans_bounds");
  const auto out = run_case(dir, "one_way", column_case(0.05, {{"one_way", true}, {"initial_velocity", {0, 0, w}}}, true));
  EXPECT_LE(worst_deviation(out, "fluid_vz_m_s", w), 1e-12 * w);
  EXPECT_LE(worst_deviation(out, "pressure_Pa", 0), 1e-9 * rho * w * w);
  const Csv audit(out / "fluid_audit.csv");
  const auto force = audit.column("particle_force_z_N"), given = audit.column("drag_on_particles_z_N");
  const auto lost = audit.column("drag_lost_by_fluid_z_N");
  for (std::size_t r = 0; r < audit.rows(); ++r) {
    EXPECT_NEAR(force[r], expected, 1e-9 * expected) << "row " << r;
    EXPECT_NEAR(given[r], expected, 1e-9 * expected) << "row " << r;
    EXPECT_EQ(lost[r], 0.0) << "row " << r;
  }
}

TEST(VansWalls, PlanePoiseuilleBetweenTwoWallsInX) {
  // An empty channel walled in x (4 mm, 16 cells of 0.25 mm), periodic in y, driven up z by
  // p_base = G Lz (G = 1e4 Pa/m, 0.1 Pa s, Re ~ 5): u(x) = G x (L - x) / (2 mu). The second-order
  // scheme with the no-slip wall at half a cell has the discrete answer exactly: the parabola at
  // the cell centres plus G h^2 / (8 mu) (its wall cells see the wall shear G L / 2 through a
  // half-cell difference). Its mean is the parabola's G L^2 / (12 mu) + G h^2 / (6 mu) (0.8 %
  // above). Steady after 0.6 s (slowest mode e^(-pi^2 mu t / (rho L^2)) = 1e-16): the layers'
  // mean w and the base flux within 1e-9 of the discrete answer (the CSV's 9 digits).
  const double lx = 0.004, h = 0.25e-3, lz = 0.002, mu = 0.1, gradient = 1e4;
  json c = column_case(0.6, {{"viscosity", mu}, {"base_pressure", {{"type", "constant"}, {"value", gradient * lz}}}}, false);
  c["domain"] = {{"lower", {0, 0, 0}}, {"upper", {lx, h, lz}}, {"periodic", {false, true, false}}};
  c["grid"] = {{"cell_size", h}, {"bottom", {{"z", 0}}}, {"top", {{"z", lz}}}};
  c["run"]["dem"]["time_step"] = 1e-4;
  c["run"]["fluid"]["time_step"] = 1e-4;  // explicit viscosity: 2 mu dt / (rho h^2) = 0.32
  double discrete = 0;
  for (int i = 0; i < 16; ++i) {
    const double x = (i + 0.5) * h;
    discrete += (gradient * x * (lx - x) / (2 * mu) + gradient * h * h / (8 * mu)) / 16;
  }
  const double parabola = gradient * lx * lx / (12 * mu);  // 0.1333 m/s
  ASSERT_NEAR(discrete, parabola, 0.008 * parabola);
  TempDir dir("vans_bounds");
  const auto out = run_case(dir, "poiseuille", c);
  EXPECT_LE(worst_deviation(out, "fluid_vz_m_s", discrete, 0.59), 1e-9 * discrete);  // the last sample
  const double q = Csv(out / "fluid_audit.csv").column("base_inflow_m3_s").back();
  EXPECT_NEAR(q / (lx * h), discrete, 1e-9 * discrete);
}

TEST(DarcyInlet, FrozenBedTakesDarcysPressureDropForTheInletFlux) {
  // darcy_compressible, incompressible, with 1 mm/s entering the bed: p_b = eta U L / k with
  // Kozeny-Carman's k = d^2 n^3 / (180 (1 - n)^2) (the bed is uniform, the pressure linear):
  // 1e-9, the pressure solve's tolerance being 1e-10.
  const double superficial = 1e-3, n = 1 - pi / 6, d = 1e-3;
  const double k = d * d * n * n * n / (180 * (1 - n) * (1 - n)), expected = 1e-3 * superficial * height / k;
  TempDir dir("vans_bounds");
  const json fluid = {{"type", "darcy_compressible"}, {"compressibility", 0}, {"base", "inflow"},
                      {"base_velocity", {{"type", "constant"}, {"value", superficial}}}};
  const auto out = run_case(dir, "darcy", column_case(0.01, fluid, true));
  const Csv audit(out / "fluid_audit.csv");
  EXPECT_NEAR(audit.column("base_pressure_Pa").back(), expected, 1e-9 * expected);
  EXPECT_NEAR(audit.column("base_inflow_m3_s").back(), superficial * area, 1e-12 * superficial * area);
  EXPECT_NEAR(audit.column("particle_force_z_N").back(), expected * area, 1e-9 * expected * area);
}

}  // namespace
}  // namespace quicksand::test
