// Love-Weber sums on contacts whose stress is known by hand (docs/theory.md §7.1).
#include "stress_kernel.hpp"

#include <gtest/gtest.h>

namespace quicksand::probes {
namespace {

TEST(LoveWeber, TwoSpheresPressedAlongZ) {
  // docs/theory.md §7.1: F = 2 N along z, |l| = 2R = 1 mm, V = 1e-6 m^3: sigma_zz = 2R F / V = 2000
  // Pa, compression positive; every other component 0. The pair either way round gives the same.
  ContactSample c;
  c.normal = {0, 0, 1}, c.branch = {0, 0, 1e-3}, c.normal_force = 2.0;
  ContactSample reversed = c;
  reversed.normal = {0, 0, -1}, reversed.branch = {0, 0, -1e-3};
  for (const auto& s : {love_weber({c}, 1e-6), love_weber({reversed}, 1e-6)})
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(s[i][j], i == 2 && j == 2 ? 2000.0 : 0.0, 1e-9);
}

TEST(LoveWeber, TangentialForceGivesTheShearComponent) {
  // A contact along z carrying 1 N along x on the upper particle: sigma_xz = F_x l_z / V = 1000 Pa
  // (force index first), sigma_zx = 0.
  ContactSample c;
  c.normal = {0, 0, 1}, c.branch = {0, 0, 1e-3}, c.normal_force = 0, c.tangential_force = {1, 0, 0};
  const Tensor3 s = love_weber({c}, 1e-6);
  EXPECT_NEAR(s[0][2], 1000.0, 1e-9);
  EXPECT_NEAR(s[2][0], 0.0, 1e-12);
}

TEST(StressInvariants, UniaxialCompression) {
  // sigma = diag(0, 0, 3) kPa: p = 1 kPa, q = 3 kPa, deviator diag(-1, -1, 2) kPa. Exact: 1e-9.
  const Tensor3 s = {{{0, 0, 0}, {0, 0, 0}, {0, 0, 3000}}};
  const auto r = stress_invariants(s);
  EXPECT_NEAR(r.mean, 1000, 1e-9);
  EXPECT_NEAR(r.q, 3000, 1e-9);
  EXPECT_NEAR(r.deviator[0][0], -1000, 1e-9);
  EXPECT_NEAR(r.deviator[2][2], 2000, 1e-9);
}

}  // namespace
}  // namespace quicksand::probes
