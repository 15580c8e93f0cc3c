// The open bounds of fluid.vans_incompressible, run through the CLI: the base and a drained top
// pass fluid through (zero normal gradient of the velocity, advective flux with the upwind
// value), so an empty periodic column's uniform flow coasts and a frozen bed's particles carry
// the whole pressure drop. Column and bed: 4 x 4 x 20 cells of 1 mm between fixed bounds.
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

// The largest deviation of any layer's fluid_vz (or pressure) from `expected`, over all samples.
double worst_deviation(const fs::path& out, const std::string& column, double expected) {
  const Csv csv(out / "fluid_profiles.csv");
  double worst = 0;
  for (const double v : csv.column(column)) worst = std::max(worst, std::abs(v - expected));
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

}  // namespace
}  // namespace quicksand::test
