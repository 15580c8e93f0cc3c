// The reference paper's projected anisotropies (a_c, a_F, a_s), the strong/weak split and the
// rose histogram, on sets whose moments are known by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fabric_kernel.hpp"

namespace quicksand::probes {
namespace {

constexpr double pi = std::numbers::pi;

TEST(ProjectedAngle, FoldsIntoHalfTurnAndSkipsTheThirdAxis) {
  // theta = atan2(n_z, n_x) in [0, pi): a contact and its reverse give the same angle.
  const double c = std::cos(0.7), s = std::sin(0.7);
  EXPECT_NEAR(projected_angle({0.6 * c, 0.8, 0.6 * s}, 0, 2), 0.7, 1e-15);
  EXPECT_NEAR(projected_angle({-0.6 * c, 0.8, -0.6 * s}, 0, 2), 0.7, 1e-15);
  EXPECT_NEAR(projected_angle({-1, 0, 0}, 0, 2), 0.0, 1e-15);
  EXPECT_TRUE(std::isnan(projected_angle({0, 1, 0}, 0, 2)));  // along y: no angle in x-z
}

TEST(PlanarAnisotropy, SetWithKnownMoments) {
  // Angles 0, 0, pi/2, pi/4: <cos 2 theta> = (1 + 1 - 1 + 0)/4 = 1/4, <sin 2 theta> = 1/4, so
  // a = 2 sqrt(2)/4 = 0.70711 and theta_a = atan2(1, 1)/2 = pi/8. Round-off: 1e-14.
  const auto r = planar_anisotropy({0.0, 0.0, pi / 2, pi / 4});
  EXPECT_NEAR(r.a, std::sqrt(2.0) / 2, 1e-14);
  EXPECT_NEAR(r.direction, pi / 8, 1e-14);
  EXPECT_EQ(r.contacts, 4u);
}

TEST(PlanarAnisotropy, WeightsFollowTheSecondFourierMode) {
  // M = 90 evenly spaced angles weighted by 1 + a cos 2(theta - theta_0): discrete orthogonality
  // (M >= 3) makes the weighted moments (a/2) cos 2 theta_0, (a/2) sin 2 theta_0 exactly, so
  // a_F = a = 0.4 and theta_F = theta_0 = 2.5 rad (a direction past pi/2 comes back as given).
  // NaN angles are skipped. Round-off: 1e-12.
  std::vector<double> theta, w;
  for (int k = 0; k < 90; ++k) {
    theta.push_back((k + 0.5) * pi / 90);
    w.push_back(1 + 0.4 * std::cos(2 * (theta.back() - 2.5)));
  }
  theta.push_back(std::nan("")), w.push_back(5.0);
  const auto r = planar_anisotropy(theta, w);
  EXPECT_NEAR(r.a, 0.4, 1e-12);
  EXPECT_NEAR(r.direction, 2.5, 1e-12);
  EXPECT_EQ(r.contacts, 90u);
  EXPECT_NEAR(planar_anisotropy(theta).a, 0.0, 1e-12);  // unweighted: uniform
}

TEST(StrongWeak, HandCountedSplit) {
  // Forces 1, 2, 3, 6: mean 3, strong is F_n > 3 (strictly): one contact, 6 of the 12 N.
  const auto s = strong_weak_split({1, 2, 3, 6}, 1.0);
  EXPECT_DOUBLE_EQ(s.threshold, 3.0);
  EXPECT_EQ(s.strong, 1u);
  EXPECT_EQ(s.weak, 3u);
  EXPECT_DOUBLE_EQ(s.strong_contact_share, 0.25);
  EXPECT_DOUBLE_EQ(s.strong_force_share, 0.5);
  EXPECT_DOUBLE_EQ(s.weak_force_share, 0.5);
  EXPECT_EQ(strong_weak_split({1, 2, 3, 6}, 0.5).strong, 3u);  // threshold 1.5
}

TEST(StrongWeak, SharesSumToTheWhole) {
  // 10 000 exponential forces (the classic weak-network shape): strong + weak is every contact
  // and every newton, each summed on its own: 1e-12 (round-off of 1e4 terms).
  std::mt19937_64 gen(3);
  std::vector<double> fn;
  double total = 0;
  for (int k = 0; k < 10000; ++k) {
    fn.push_back(-std::log(1.0 - static_cast<double>(gen() >> 11) * 0x1.0p-53));
    total += fn.back();
  }
  const auto s = strong_weak_split(fn, 1.0);
  EXPECT_EQ(s.strong + s.weak, fn.size());
  EXPECT_NEAR(s.strong_contact_share + s.weak_contact_share, 1.0, 1e-15);
  EXPECT_NEAR(s.strong_force_share + s.weak_force_share, 1.0, 1e-12);
  EXPECT_NEAR(s.strong_force + s.weak_force, total, 1e-12 * total);
  // For an exponential law, P(f > <f>) = 1/e = 0.368 and its force share 2/e = 0.736; 1e4
  // samples: standard errors 0.005 and 0.006, tolerance 0.03.
  EXPECT_NEAR(s.strong_contact_share, std::exp(-1.0), 0.03);
  EXPECT_NEAR(s.strong_force_share, 2 * std::exp(-1.0), 0.03);
}

TEST(AngleHistogram, CountsAndForcesLandInTheirBins) {
  // 4 bins of pi/4: 0.1 -> 0, 0.9 -> 1, 3.1 -> 3 (and pi - 1e-17 rounds into the last bin).
  const auto h = angle_histogram({0.1, 0.9, 0.95, 3.1, std::nan("")}, {1, 2, 4, 8, 16}, 3.0, 4);
  EXPECT_EQ(h.contacts, (std::vector<double>{1, 2, 0, 1}));
  EXPECT_EQ(h.force, (std::vector<double>{1, 6, 0, 8}));
  EXPECT_EQ(h.strong, (std::vector<double>{0, 1, 0, 1}));
  EXPECT_EQ(angle_histogram({pi - 1e-17}, {1}, 0, 4).contacts[3], 1.0);
}

}  // namespace
}  // namespace quicksand::probes
