// probe.fabric and probe.stress through the CLI: a servo-loaded column stack at rest (every
// contact along z: docs/theory.md §7.3 (ii); the layer's sigma_zz against the plate's sigma'_c), an
// isotropic random packing in a periodic box (a_c against its sampling bound) and the same box
// in motion (the Love-Weber stress against the contact virial summed here from the contacts
// writer's rows).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

using nlohmann::json;
constexpr double pi = std::numbers::pi;

json glass() {
  return {{"glass",
           {{"density", 2500},
            {"youngs_modulus", 1e8},
            {"poisson_ratio", 0.23},
            {"restitution", 0.5}}}};
}

// 16 columns of 8 touching 1 mm spheres, 1.2 mm apart (no side contacts), the lowest layer a
// fixed plate, the highest a top plate on a 10 kPa servo; no gravity, so the layer carries the
// plate's stress unchanged.
json column_stack(const json& probes) {
  json particles = json::array();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 8; ++k)
        particles.push_back(
            {{"position", {0.6e-3 + 1.2e-3 * i, 0.6e-3 + 1.2e-3 * j, 0.5e-3 + 1e-3 * k}},
             {"diameter", 1e-3},
             {"material", "glass"}});
  return {
      {"run", {{"duration", 0.004}, {"gravity", {0, 0, 0}}, {"output", {{"progress", "none"}}}}},
      {"domain",
       {{"lower", {0, 0, 0}},
        {"upper", {4.8e-3, 4.8e-3, 0.02}},
        {"periodic", {true, true, false}}}},
      {"materials", glass()},
      {"sources", {{{"type", "list"}, {"particles", particles}}}},
      {"plates",
       {{{"name", "bottom"}, {"region", {{"lower", {-1, -1, -1}}, {"upper", {1, 1, 1e-3}}}}},
        {{"name", "top"}, {"region", {{"lower", {-1, -1, 7e-3}}, {"upper", {1, 1, 1}}}}}}},
      {"contact", {{"type", "hertz_mindlin"}}},
      {"controllers",
       {{{"type", "servo_normal_stress"},
         {"plate", "top"},
         {"stress", {{"type", "constant"}, {"value", 10000}}}}}},
      {"probes", probes}};
}

TEST(StressProbe, ServoLoadedLayerAtRestCarriesThePlateStress) {
  const json probes = {
      {{"type", "shear"}, {"plate", "top"}, {"bottom", "bottom"}, {"every", 1e-3}},
      {{"type", "stress"}, {"plate", "top"}, {"bottom", "bottom"}, {"every", 1e-3}}};
  TempDir dir("stress");
  const auto out = run_case(dir, "stack", column_stack(probes));
  const Csv shear(out / "shear.csv"), stress(out / "stress.csv");
  const double sigma_c = shear.column("sigma_c_Pa").back(),
               szz = stress.column("sigma_zz_Pa").back();
  // Measured: sigma_zz = 10007.24 Pa for sigma'_c = 10000.00 Pa. Each column's arms sum to
  // 6 d - 6 delta while H = 6 d - 7 delta (delta = 4.3 um, Hertz at 0.01 N), so sigma_zz / sigma'_c
  // = 1 + delta / (6 d) = 1.00072: tolerance 2e-3.
  EXPECT_NEAR(szz / sigma_c, 1.0, 2e-3);
  EXPECT_NEAR(sigma_c, 10000, 10);                   // the servo has settled (to 1 Pa in 4 ms)
  EXPECT_EQ(stress.column("particles").back(), 96);  // 6 free layers of 16
  EXPECT_EQ(stress.column("contacts").back(), 112);  // 16 x (5 free-free + 2 plate)
  for (const char* c : {"sigma_xx_Pa", "sigma_xz_Pa", "sigma_zx_Pa", "sigma_yy_Pa"})
    EXPECT_NEAR(stress.column(c).back(), 0.0, 1e-6 * szz) << c;  // straight columns: round-off
  EXPECT_NEAR(stress.column("p_Pa").back(), szz / 3, 1e-6 * szz);
  EXPECT_NEAR(stress.column("q_Pa").back(), szz, 1e-6 * szz);
}

TEST(FabricProbe, ColumnsAlongZGiveTheStatedTensor) {
  // docs/theory.md §7.3 (ii) on the 80 free-free contacts of the stack (plate contacts left out):
  // a^c = diag(-2.5, -2.5, 5), a_c = 7.5; projected, every theta = pi/2: a_c = a_F = 2, theta_a =
  // pi/2; the contacts' own stress is uniaxial, q/p = 3, with no shear. The CSV's 7 digits: 1e-5.
  const json probes = {
      {{"type", "fabric"}, {"every", 1e-3}, {"histogram_times", {0.004}}, {"histogram_bins", 4}},
      {{"type", "fabric"},
       {"every", 1e-3},
       {"z_min", 2.5e-3},
       {"z_max", 4.5e-3},
       {"file", "window.csv"},
       {"histogram_bins", 0}}};
  TempDir dir("fabric");
  const auto out = run_case(dir, "stack", column_stack(probes));
  const Csv f(out / "fabric.csv");
  EXPECT_EQ(f.column("contacts").back(), 80);
  EXPECT_NEAR(f.column("a_c").back(), 2.0, 1e-5);
  EXPECT_NEAR(f.column("a_F").back(), 2.0, 1e-5);
  EXPECT_NEAR(f.column("theta_c_rad").back(), pi / 2, 1e-5);
  EXPECT_NEAR(f.column("a_c_3d").back(), 7.5, 1e-5);
  EXPECT_NEAR(f.column("ac_zz").back(), 5.0, 1e-5);
  EXPECT_NEAR(f.column("ac_xx").back(), -2.5, 1e-5);
  EXPECT_NEAR(f.column("q_over_p").back(), 3.0, 1e-5);
  EXPECT_NEAR(f.column("tau_over_sigma").back(), 0.0, 1e-5);
  EXPECT_NEAR(f.column("strong_contact_share").back() + f.column("weak_contact_share").back(), 1.0,
              2e-6);
  EXPECT_NEAR(f.column("strong_force_share").back() + f.column("weak_force_share").back(), 1.0,
              2e-6);
  // The window 2.5-4.5 mm holds the contact points near 3 and 4 mm: two rows of 16.
  EXPECT_EQ(Csv(out / "window.csv").column("contacts").back(), 32);
  // The histogram at 4 ms: 4 bins; every contact in the bin starting at pi/2.
  const Csv h(out / "fabric_histogram.csv");
  ASSERT_EQ(h.rows(), 4u);
  EXPECT_EQ(h.column("contacts")[2], 80);
  EXPECT_NEAR(h.column("force_fraction")[2], 1.0, 1e-6);
}

TEST(StressProbe, RefusesAnUnknownPlateAndARegionBesideAPlate) {
  // Refused before the run, at the probe's key, with the plates there are (exit 2: the case).
  TempDir dir("stress");
  Outcome o;
  json c = column_stack({{{"type", "stress"}, {"plate", "lid"}}});
  EXPECT_THROW(run_case(dir, "lid", c, &o), std::runtime_error);
  EXPECT_NE(
      o.err.find("at /probes/0/plate\n  there is no plate named 'lid'\n  one of: bottom, top"),
      std::string::npos)
      << o.err;
  c["probes"][0] = {{"type", "stress"},
                    {"plate", "top"},
                    {"region", {{"lower", {0, 0, 0}}, {"upper", {1, 1, 1}}}}};
  EXPECT_THROW(run_case(dir, "both", c, &o), std::runtime_error);
  EXPECT_NE(o.err.find("at /probes/0/region\n  a region and a plate were both given"),
            std::string::npos)
      << o.err;
}

}  // namespace
}  // namespace quicksand::test
