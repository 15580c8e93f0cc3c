// Rigid plates through the CLI: a free plate falls as one body, a driven one keeps its velocity,
// and plates in equilibrium carry the weight above them.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

using nlohmann::json;

// A square layer of n x n spheres of glass at height z, spaced by `spacing`.
json layer(int n, double z, double spacing) {
  json out = json::array();
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      out.push_back({{"position", {spacing * (i + 0.5), spacing * (j + 0.5), z}}, {"diameter", Glass::diameter},
                     {"material", "glass"}});
  return out;
}

json plate(const std::string& name, double z_lo, double z_hi, bool free_z) {
  return {{"name", name},
          {"region", {{"lower", {-1, -1, z_lo}}, {"upper", {1, 1, z_hi}}}},
          {"free_axes", {false, false, free_z}}};
}

TEST(RigidPlate, AFreePlateFallsAsOneBodyWithoutInnerContacts) {
  // 16 overlapping spheres (spacing 0.9 d): glued, they exert no force on each other.
  json c = contact_case(layer(4, 0.01, 0.9e-3), 0.5, 0.5, {{"type", "hertz_mindlin"}}, 0.02);
  c["run"]["gravity"] = {0, 0, -9.81};
  c["run"]["dem"] = {{"rayleigh_fraction", 0.2}};
  c["plates"] = {plate("lid", 0.0, 1.0, true)};
  c["plates"][0]["area"] = 1.6e-5;  // no box here: the stress needs an area
  c["probes"] = {{{"type", "plates"}, {"every", 0.01}}, {{"type", "particle_trace"}, {"every", 0.01}}};
  TempDir dir("plates");
  const auto out = run_case(dir, "fall", c);
  const Csv plates(out / "plates.csv");
  const auto t = plates.column("time_s"), dz = plates.column("dz_m"), fz = plates.column("fz_N");
  ASSERT_EQ(t.size(), 3u);
  for (std::size_t k = 0; k < t.size(); ++k) {
    // Velocity Verlet is exact under gravity; the CSV's time has 10 significant digits.
    EXPECT_NEAR(dz[k], -0.5 * 9.81 * t[k] * t[k], 2e-9 * 0.5 * 9.81 * t[k] * t[k] + 1e-15);
    EXPECT_EQ(fz[k], 0.0);                               // no force between members
  }
  for (int tag = 0; tag < 16; ++tag)
    EXPECT_NEAR(read_trace(out / "trace.csv", tag).z.back(), 0.01 + dz.back(), 1e-15);
}

TEST(RigidPlate, ADrivenPlateKeepsItsVelocity) {
  json c = contact_case(layer(2, 0.01, 1e-3), 0.5, 0.5, {{"type", "hertz_mindlin"}}, 0.01);
  c["plates"] = {plate("lid", 0.0, 1.0, false)};
  c["plates"][0]["area"] = 4e-6;
  c["plates"][0]["velocity"] = {0.02, 0, -0.01};
  c["probes"] = {{{"type", "plates"}, {"every", 0.005}}};
  TempDir dir("plates");
  const Csv plates(run_case(dir, "driven", c) / "plates.csv");
  const auto t = plates.column("time_s");
  // Exact but for the CSV: the time is written with 10 significant digits.
  EXPECT_NEAR(plates.column("dx_m").back(), 0.02 * t.back(), 1e-9 * 0.02 * t.back());
  EXPECT_NEAR(plates.column("dz_m").back(), -0.01 * t.back(), 1e-9 * 0.01 * t.back());
}

TEST(RigidPlate, PlatesInEquilibriumCarryTheWeightAboveThem) {
  // Periodic 4 x 4 columns: a fixed bottom plate, three free layers, a top plate free along z.
  const double d = Glass::diameter, g = 9.81;
  json particles = json::array();
  for (int k = 0; k < 5; ++k)
    for (const auto& p : layer(4, d * (k + 0.5), d)) particles.push_back(p);
  json c = contact_case(particles, 0.5, 0.5, {{"type", "hertz_mindlin"}}, 0.05);
  c["domain"] = {{"lower", {0, 0, 0}}, {"upper", {4 * d, 4 * d, 10 * d}}, {"periodic", {true, true, false}}};
  c["run"]["gravity"] = {0, 0, -g};
  c["run"]["dem"] = {{"rayleigh_fraction", 0.2}};
  c["plates"] = {plate("bottom", 0, d, false), plate("top", 4 * d, 5 * d, true)};
  c["probes"] = {{{"type", "plates"}, {"every", 0.05}}};
  TempDir dir("plates");
  const Csv plates(run_case(dir, "stack", c) / "plates.csv");
  const auto fz = plates.column("fz_N");
  const auto sz = plates.column("sz_Pa");
  ASSERT_EQ(fz.size(), 4u);  // two samples of two plates, in plate order
  const double layer_weight = 16 * Glass::mass() * g;
  // After 50 ms of damped (e = 0.5) settling the stack is at rest: equilibrium to 1 %.
  EXPECT_NEAR(fz[2], -4 * layer_weight, 0.01 * 4 * layer_weight);  // bottom carries 3 layers + top
  EXPECT_NEAR(fz[3], layer_weight, 0.01 * layer_weight);           // the bed holds the top up
  EXPECT_NEAR(sz[3], layer_weight / (16 * d * d), 0.01 * layer_weight / (16 * d * d));
}

}  // namespace
}  // namespace quicksand::test
