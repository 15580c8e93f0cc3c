// The example contact law against closed forms: an undamped head-on collision of two equal
// spheres lasts half a period of the spring, t_c = pi sqrt(m* / k), and gives back the speed;
// a sphere settled on a floor in a run through the CLI overlaps it by m g / k.
#include <cmath>
#include <numbers>

#include "quicksand/interfaces/contact_model.hpp"
#include "quicksand/testing/plugin_test.hpp"
#include "src/linear_spring_kernel.hpp"

namespace {

namespace qt = quicksand::plugin_test;

TEST(LinearSpring, SchemaMatchesCode) { qt::expect_schemas_match_code(qt::LoadedPlugin()); }

TEST(LinearSpring, AHeadOnCollisionLastsHalfASpringPeriod) {
  const qt::LoadedPlugin plugin;
  const double k = 1000.0;  // N/m
  auto law = plugin.create<quicksand::ContactModel>("linear_spring", {{"stiffness", k}});

  quicksand::SimulationState state;
  for (double x : {-0.0051, 0.0051}) {  // two spheres of r = 5 mm, 0.2 mm apart, closing at 0.2 m/s
    quicksand::ParticleSeed seed;
    seed.position[0] = x;
    seed.velocity[0] = x < 0 ? 0.1 : -0.1;
    seed.radius = 0.005;
    state.particles.add(seed, 1000.0);
  }
  auto& p = state.particles;
  quicksand::dem::PairList pairs;
  pairs.i = {0};
  pairs.j = {1};
  pairs.normal_force = {0};
  pairs.tangential_force = {0};
  pairs.tangential_vector = {0, 0, 0};
  pairs.sliding = {0};
  quicksand::dem::WallPairList walls;
  law->initialize(state);

  const double m_eff = p.mass[0] / 2;
  const double t_c = example_contact::contact_time(m_eff, k, 0.0);
  const double dt = t_c / 2000;
  quicksand::ContactView view{p, state.materials, state.domain, pairs, walls, dt};
  double touching = 0;                       // s
  for (int step = 0; step < 6000; ++step) {  // velocity Verlet, as the loop integrates
    for (std::size_t i = 0; i < 2; ++i)
      p.vx[i] += 0.5 * dt * p.fx[i] / p.mass[i], p.x[i] += dt * p.vx[i];
    p.clear_forces();
    law->add_forces(view);
    for (std::size_t i = 0; i < 2; ++i) p.vx[i] += 0.5 * dt * p.fx[i] / p.mass[i];
    if (pairs.normal_force[0] > 0) touching += dt;
  }
  QUICKSAND_EXPECT_WITHIN(touching, t_c, 2 * dt,
                          "the start and the end of the contact are each resolved to one step");
  QUICKSAND_EXPECT_WITHIN_RELATIVE(
      p.vx[1], 0.1, 1e-5,
      "an undamped spring gives back the approach speed; velocity Verlet's energy "
      "error is O((omega dt)^2) = 2.5e-6");
  QUICKSAND_EXPECT_WITHIN_RELATIVE(law->max_stable_time_step(state), t_c / 5, 1e-12,
                                   "t_c / 5 by definition");
}

TEST(LinearSpring, ASphereSettledOnTheFloorOverlapsItByMgOverK) {
  const double d = 0.01, rho = 1000, k = 1000, g = 9.81;
  const nlohmann::json doc = {
      {"run", {{"duration", 0.05}, {"output", {{"every", 0.01}}}}},
      {"materials",
       {{"glass",
         {{"density", rho},
          {"youngs_modulus", 1e8},
          {"poisson_ratio", 0.23},
          {"friction", 0.5},
          {"restitution", 0.9}}}}},
      {"walls", {{{"point", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"material", "glass"}}}},
      {"contact", {{"type", "linear_spring"}, {"stiffness", k}, {"damping_ratio", 0.7}}},
      {"sources",
       {{{"type", "list"},
         {"particles", {{{"position", {0, 0, d / 2}}, {"diameter", d}, {"material", "glass"}}}}}}},
      {"probes", {{{"type", "particle_trace"}, {"every", 0.01}}}}};
  const auto run = qt::run_case(doc, qt::work_dir(""));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto z = qt::csv_column(run.output / "trace.csv", "z_m");
  ASSERT_FALSE(z.empty());
  const double m = rho * std::numbers::pi * d * d * d / 6;
  QUICKSAND_EXPECT_WITHIN(d / 2 - z.back(), m * g / k, 1e-12,
                          "static balance k delta = m g; the released oscillation has decayed as "
                          "exp(-zeta omega t) = exp(-48) by t = 0.05 s");
}

}  // namespace
