// The per-contact writer (writer.contacts) and frozen (pinned) particles through the CLI, against
// the Hertz force and impact of docs/theory.md §2.2 and the Coulomb cap of 2.3.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

using nlohmann::json;

// F = 4/3 E* sqrt(R*) delta^(3/2) (docs/theory.md §2.2).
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
  EXPECT_NEAR(csv.column("normal_force_N")[0], hertz_force(Glass::radius, overlap),
              1e-12 * hertz_force(Glass::radius, overlap));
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
  const auto sliding = csv.column("sliding"), fn = csv.column("normal_force_N"),
             ft = csv.column("tangential_force_N");
  const auto tx = csv.column("ft_x_N"), ty = csv.column("ft_y_N"), tz = csv.column("ft_z_N");
  // t = 0: nothing has moved, so the spring is empty and (e = 1, no dashpot) no friction acts.
  EXPECT_EQ(sliding.front(), 0.0);
  EXPECT_EQ(csv.column("spring_x_m").front(), 0.0);  // it held one step (v dt = 5.4e-7 m) before
  EXPECT_EQ(ft.front(), 0.0);
  const std::size_t last = csv.rows() - 1;
  EXPECT_EQ(sliding[last], 1.0);
  // The capped force is scaled to mu F_n: equal to a few roundings.
  EXPECT_NEAR(ft[last], mu * fn[last], 1e-12 * mu * fn[last]);
  EXPECT_NEAR(std::sqrt(tx[last] * tx[last] + ty[last] * ty[last] + tz[last] * tz[last]), ft[last],
              1e-12 * ft[last]);
  EXPECT_LT(tx[last], 0.0);                        // against the sliding direction
  EXPECT_EQ(tz[last], 0.0);                        // in the tangent plane
  EXPECT_GT(csv.column("spring_x_m")[last], 0.0);  // reset on sliding so that -k_t s = F_t
}

// A free sphere at 1 m/s onto a frozen one, elastic: the contact lasts 2.94328 delta_max / v with
// m* = m of the free sphere (the frozen one counts as infinitely heavy; two free spheres would
// give m* = m/2 and a duration 24 % shorter) and R* = R/2. DEM step 0.01 Rayleigh times: some
// 400 steps per contact, so the duration counted in steps is within 1 step (0.25 %) of it: 1 %.
TEST(Frozen, AFreeSphereReboundsFromAFrozenOneAsFromInfiniteMass) {
  TempDir dir("contacts");
  json free = sphere(-(Glass::diameter + 1e-6), 0), pinned = sphere(0, 0);
  free["velocity"] = {1.0, 0, 0};
  pinned["frozen"] = true;
  json c = contact_case({free, pinned}, 1.0, 0.0, {{"type", "hertz_mindlin"}}, 1.2e-4);
  c["run"]["dem"] = {{"rayleigh_fraction", 0.01}};
  const auto out = run_case(dir, "frozen", c);
  const Trace a = read_trace(out / "trace.csv", 0), b = read_trace(out / "trace.csv", 1);
  const double dt = dem_time_step(out);
  double duration = 0;
  for (double f : a.fx) duration += f != 0 ? dt : 0.0;
  const double m = Glass::mass(), r_eff = Glass::radius / 2, v = 1.0;
  const double delta_max =
      std::pow(15 * m * v * v / (16 * Glass::e_star() * std::sqrt(r_eff)), 0.4);
  EXPECT_NEAR(duration, 2.94328 * delta_max / v, 0.01 * 2.94328 * delta_max / v);
  EXPECT_NEAR(a.vx.back(), -1.0, 1e-4);  // elastic: the free sphere returns with its speed
  ASSERT_FALSE(b.t.empty());
  for (std::size_t k = 0; k < b.t.size(); ++k) {  // the frozen sphere never moved
    EXPECT_EQ(b.x[k], 0.0);
    EXPECT_EQ(b.z[k], 0.0);
    EXPECT_EQ(b.vx[k], 0.0);
  }
  EXPECT_NE(*std::max_element(b.fx.begin(), b.fx.end()), 0.0);  // though it felt the impact
}

// "freeze" on a source: of two spheres 3 d apart under gravity, the one in the box stays where
// it is; the other falls g t^2 / 2 (velocity Verlet is exact under constant gravity).
TEST(Frozen, ASourceFreezesTheParticlesInItsBox) {
  TempDir dir("contacts");
  json c = contact_case(json::array(), 0.9, 0.5, {{"type", "hertz_mindlin"}}, 1e-3);
  c["run"]["gravity"] = {0, 0, -9.81};
  c["sources"] = {{{"type", "lattice"},
                   {"material", "glass"},
                   {"diameter", Glass::diameter},
                   {"counts", {1, 1, 2}},
                   {"spacing", 3e-3},
                   {"freeze", {{"upper", {1, 1, 2e-3}}}}}};
  c["probes"][0]["every"] = 5e-4;
  const auto out = run_case(dir, "box", c);
  const Trace low = read_trace(out / "trace.csv", 0), high = read_trace(out / "trace.csv", 1);
  ASSERT_EQ(low.t.size(), 3u);
  EXPECT_EQ(low.z.back(), low.z.front());
  EXPECT_EQ(low.z.front(), 1.5e-3);
  EXPECT_EQ(low.vz.back(), 0.0);
  const double t = high.t.back();
  EXPECT_NEAR(high.z.front() - high.z.back(), 0.5 * 9.81 * t * t, 1e-12);
}

TEST(Frozen, AFrozenListParticleWithAVelocityIsRefused) {
  TempDir dir("contacts");
  json s = sphere(0, 0);
  s["frozen"] = true;
  s["velocity"] = {1.0, 0, 0};
  dir.write("c.json", contact_case(json::array({s}), 0.9, 0.5, {{"type", "hertz_mindlin"}}, 1e-6));
  const auto o = run_shell(cli() + " run c.json --output c", dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_NE(o.err.find("/sources/0/particles/0"), std::string::npos) << o.err;
}

}  // namespace
}  // namespace quicksand::test
