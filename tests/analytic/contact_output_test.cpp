// The per-contact writer (writer.contacts) through the CLI, against the Hertz force of physics.md
// 2.2 and the Coulomb cap of 2.3.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

using nlohmann::json;

// F = 4/3 E* sqrt(R*) delta^(3/2) (physics.md 2.2).
double hertz_force(double r_eff, double overlap) {
  return 4.0 / 3.0 * Glass::e_star() * std::sqrt(r_eff) * std::pow(overlap, 1.5);
}

// A case of `particles` at rest writing every contact at t = 0 only.
json pressed(const json& particles, double friction) {
  json c = contact_case(particles, 0.9, friction, {{"type", "hertz_mindlin"}}, 1e-6);
  c["probes"] = json::array();
  c["writers"] = {{{"type", "contacts"}, {"at", {0.0}}}};
  return c;
}

json sphere(double x, double z) {
  return {{"position", {x, 0, z}}, {"diameter", Glass::diameter}, {"material", "glass"}};
}

// The overlap comes from positions of ~5e-4 m (rounding ~1e-19 m) against 1e-5 m: 1e-12 relative
// is far above it, and the force of that overlap is the kernel's arithmetic (a few roundings).
TEST(ContactsWriter, APressedPairHasItsOverlapAndTheHertzForce) {
  TempDir dir("contacts");
  const double delta = 1e-5;
  const double x = Glass::radius - delta / 2;
  const auto out = run_case(dir, "pair", pressed({sphere(-x, 0), sphere(x, 0)}, 0.5));
  const Csv csv(out / "contacts.csv");
  ASSERT_EQ(csv.rows(), 1u);
  EXPECT_EQ(csv.column("time_s")[0], 0.0);
  EXPECT_EQ(csv.column("tag_i")[0], 0.0);
  EXPECT_EQ(csv.column("tag_j")[0], 1.0);
  EXPECT_EQ(csv.column("wall")[0], -1.0);
  const double overlap = csv.column("overlap_m")[0];
  EXPECT_NEAR(overlap, delta, 1e-12 * delta);
  EXPECT_NEAR(csv.column("normal_force_N")[0], hertz_force(Glass::radius / 2, overlap),
              1e-12 * hertz_force(Glass::radius / 2, overlap));
  EXPECT_EQ(csv.column("tangential_force_N")[0], 0.0);  // at rest: no spring, no dashpot
  EXPECT_EQ(csv.column("ft_x_N")[0], 0.0);
  EXPECT_EQ(csv.column("normal_x")[0], 1.0);
  EXPECT_NEAR(csv.column("contact_x_m")[0], 0.0, 1e-18);  // the midpoint of equal spheres
  EXPECT_EQ(csv.column("sliding")[0], 0.0);
}

TEST(ContactsWriter, ASphereOnAWallHasItsOverlapAndTheHertzForce) {
  TempDir dir("contacts");
  const double delta = 1e-5;
  json c = pressed(json::array({sphere(0, Glass::radius - delta)}), 0.5);
  c["walls"] = floor_wall();
  const auto out = run_case(dir, "wall", c);
  const Csv csv(out / "contacts.csv");
  ASSERT_EQ(csv.rows(), 1u);
  EXPECT_EQ(csv.column("tag_i")[0], 0.0);
  EXPECT_EQ(csv.column("tag_j")[0], -1.0);
  EXPECT_EQ(csv.column("wall")[0], 0.0);
  const double overlap = csv.column("overlap_m")[0];
  EXPECT_NEAR(overlap, delta, 1e-12 * delta);
  // Sphere on a plane of the same glass: R* = R.
  EXPECT_NEAR(csv.column("normal_force_N")[0], hertz_force(Glass::radius, overlap), 1e-12 * hertz_force(Glass::radius, overlap));
  EXPECT_EQ(csv.column("normal_z")[0], -1.0);  // into the wall
  EXPECT_EQ(csv.column("contact_z_m")[0], 0.0);
}

// A pressed sphere sliding at 2 m/s along the floor, mu = 0.3, e = 1 (no dashpot): the spring
// reaches the cap mu F_n after a few steps (k_t v dt ~ 3.5e-3 N per step against ~1.5e-2 N) and
// friction slows the contact point by only ~0.2 m/s in the 20 steps written.
TEST(ContactsWriter, AnObliqueSlidingContactIsFlaggedAtTheCoulombCap) {
  TempDir dir("contacts");
  const double mu = 0.3;
  json s = sphere(0, Glass::radius - 1e-5);
  s["velocity"] = {2.0, 0, 0};
  json c = contact_case(json::array({s}), 1.0, mu, {{"type", "hertz_mindlin"}}, 1e-6);
  c["walls"] = floor_wall();
  c["probes"] = json::array();
  c["writers"] = {{{"type", "contacts"}, {"every", 0}}};
  c["run"]["dem"] = {{"time_step", 2.7e-7}};  // 0.02 Rayleigh times, as contact_case()
  c["run"]["duration"] = 20 * 2.7e-7;
  const auto out = run_case(dir, "slide", c);
  const Csv csv(out / "contacts.csv");
  ASSERT_GE(csv.rows(), 15u);
  const auto sliding = csv.column("sliding"), fn = csv.column("normal_force_N"), ft = csv.column("tangential_force_N");
  const auto tx = csv.column("ft_x_N"), ty = csv.column("ft_y_N"), tz = csv.column("ft_z_N");
  EXPECT_EQ(sliding.front(), 0.0);  // t = 0: one step of spring (k_t v dt), below the cap
  const std::size_t last = csv.rows() - 1;
  EXPECT_EQ(sliding[last], 1.0);
  // The capped force is scaled to mu F_n: equal to a few roundings.
  EXPECT_NEAR(ft[last], mu * fn[last], 1e-12 * mu * fn[last]);
  EXPECT_NEAR(std::sqrt(tx[last] * tx[last] + ty[last] * ty[last] + tz[last] * tz[last]), ft[last], 1e-12 * ft[last]);
  EXPECT_LT(tx[last], 0.0);  // against the sliding direction
  EXPECT_EQ(tz[last], 0.0);  // in the tangent plane
  EXPECT_GT(csv.column("spring_x_m")[last], 0.0);  // reset on sliding so that -k_t s = F_t
}

}  // namespace
}  // namespace quicksand::test
