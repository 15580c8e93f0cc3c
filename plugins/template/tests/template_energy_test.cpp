// The template plugin's tests, written with Quicksand's installed test support: its schema
// agrees with its code, its energy sum has the closed-form value, and a free fall run through
// the CLI conserves the energy it writes.
#include "src/template_energy.hpp"

#include <cmath>

#include "quicksand/testing/plugin_test.hpp"

namespace {

namespace qt = quicksand::plugin_test;

TEST(TemplatePlugin, SchemaMatchesCode) { qt::expect_schemas_match_code(qt::LoadedPlugin()); }

TEST(TemplatePlugin, EnergyOfOneParticleIsHalfMvSquaredPlusMgh) {
  quicksand::SimulationState state;
  quicksand::ParticleSeed seed;
  seed.position[2] = 0.5;  // m
  seed.velocity[0] = 2.0;  // m/s
  seed.radius = 0.01;      // m
  state.particles.add(seed, 1000.0);
  const double m = state.particles.mass[0];
  const auto e = template_plugin::energy_of(state);
  QUICKSAND_EXPECT_WITHIN_RELATIVE(e.kinetic_translational, 0.5 * m * 4.0, 1e-15,
                                   "one product, rounding only");
  QUICKSAND_EXPECT_WITHIN_RELATIVE(e.potential, m * 9.81 * 0.5, 1e-15,
                                   "-m g.x with g = (0, 0, -9.81): rounding only");
}

TEST(TemplatePlugin, FreeFallThroughTheCliConservesEnergy) {
  const nlohmann::json doc = {{"run", {{"duration", 0.01}, {"output", {{"every", 0.001}}}}},
                              {"materials",
                               {{"glass",
                                 {{"density", 2500},
                                  {"youngs_modulus", 1e8},
                                  {"poisson_ratio", 0.23},
                                  {"friction", 0.5},
                                  {"restitution", 0.9}}}}},
                              {"sources",
                               {{{"type", "lattice"},
                                 {"material", "glass"},
                                 {"diameter", 0.001},
                                 {"counts", {2, 2, 2}},
                                 {"spacing", 0.0012},
                                 {"lower", {0, 0, 0.01}}}}},
                              {"probes", {{{"type", "template_energy"}}}}};
  const auto run = qt::run_case(doc, qt::work_dir(""));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto total = qt::csv_column(run.output / "energy.csv", "total_J");
  const auto kinetic = qt::csv_column(run.output / "energy.csv", "kinetic_translational_J");
  ASSERT_GE(total.size(), 2u);
  EXPECT_GT(kinetic.back(), 0.0);  // it fell
  QUICKSAND_EXPECT_WITHIN_RELATIVE(
      total.back(), total.front(), 1e-9,
      "velocity Verlet conserves 1/2 v^2 - g.x exactly under constant gravity; "
      "what is left is the rounding of a few hundred steps");
}

}  // namespace
