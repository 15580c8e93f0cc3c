// Fabric kernels on hand-made contact sets with known answers (docs/theory.md §7.3 (i)-(iii)), the
// projected formula on a set with a known cos 2 theta moment, isotropic random sets against
// their sampling bound, and the strong/weak split.
#include "fabric_kernel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace quicksand::probes {
namespace {

constexpr double pi = std::numbers::pi;

ContactSample along(double x, double y, double z, double fn = 1.0) {
  ContactSample c;
  const double n = std::sqrt(x * x + y * y + z * z);
  c.normal = {x / n, y / n, z / n};
  c.branch = {1e-3 * x / n, 1e-3 * y / n, 1e-3 * z / n};
  c.normal_force = fn;
  return c;
}

// Uniform in [0, 1) from the raw 64-bit draws: the same on every standard library.
double uniform(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

std::array<double, 3> on_sphere(std::mt19937_64& g) {
  const double z = 2 * uniform(g) - 1, phi = 2 * pi * uniform(g), r = std::sqrt(1 - z * z);
  return {r * std::cos(phi), r * std::sin(phi), z};
}

double quadratic(const Tensor3& a, const std::array<double, 3>& n) {
  double s = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s += a[i][j] * n[i] * n[j];
  return s;
}

const Tensor3 compression_z = {
    {{-1, 0, 0}, {0, -1, 0}, {0, 0, 2}}};  // a deviator, compression along z

TEST(FabricTensors, AxisAlignedSetIsIsotropic) {
  // (i): one contact along each of +-x, +-y, +-z: phi = I/3 exactly, so a^c = 0; equal forces give
  // a^n = 0. Round-off only (sums of six terms): 1e-15.
  const std::vector<ContactSample> set = {along(1, 0, 0),  along(-1, 0, 0), along(0, 1, 0),
                                          along(0, -1, 0), along(0, 0, 1),  along(0, 0, -1)};
  const FabricTensors t = fabric_tensors(set, compression_z);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(t.phi[i][j], i == j ? 1.0 / 3.0 : 0.0, 1e-15);
      EXPECT_NEAR(t.ac[i][j], 0.0, 1e-14);
      EXPECT_NEAR(t.an[i][j], 0.0, 1e-14);
    }
  EXPECT_NEAR(t.a_c, 0.0, 1e-14);
  EXPECT_NEAR(t.f0, 1.0, 1e-15);  // tr chi_n = (1/6) sum F_n n.n / (1 + 0): the mean force
}

TEST(FabricTensors, AllAlongZGivesTheStatedTensorAnd7p5) {
  // (ii): phi = diag(0, 0, 1), a^c = diag(-2.5, -2.5, 5), a_c = sqrt(3/2 * 37.5) = 7.5, positive
  // against a deviator of compression along z. Equal forces: chi_n = diag(0, 0, f/6), so a^n is
  // the same tensor (a_n = 7.5). Exact formulas: 1e-12.
  const std::vector<ContactSample> set = {along(0, 0, 1, 2.0), along(0, 0, -1, 2.0),
                                          along(0, 0, 1, 2.0)};
  const FabricTensors t = fabric_tensors(set, compression_z);
  EXPECT_NEAR(t.phi[2][2], 1.0, 1e-15);
  EXPECT_NEAR(t.ac[0][0], -2.5, 1e-12);
  EXPECT_NEAR(t.ac[1][1], -2.5, 1e-12);
  EXPECT_NEAR(t.ac[2][2], 5.0, 1e-12);
  EXPECT_NEAR(t.a_c, 7.5, 1e-12);
  EXPECT_NEAR(t.f0, 2.0 / 6.0, 1e-12);
  EXPECT_NEAR(t.a_n, 7.5, 1e-12);
  EXPECT_NEAR(t.a_t, 0.0, 1e-15);
  // Against the opposite deviator (extension along z) the same magnitude is negative.
  Tensor3 extension = compression_z;
  for (auto& row : extension)
    for (double& v : row) v = -v;
  EXPECT_NEAR(fabric_tensors(set, extension).a_c, -7.5, 1e-12);
}

TEST(FabricTensors, SampledDensityRecoversKnownTensors) {
  // (iii): normals drawn from E(n) = (1 + a:nn)/(4 pi), a = a0 diag(-1/2, -1/2, 1), a0 = 0.5
  // (rejection sampling), normal forces f0 (1 + b:nn) and tangential forces
  // f0 [g n - (n.g n) n] with traceless b and g: the estimators' expectations are a, b and g
  // exactly (docs/theory.md §7.3; the 15/3 of a^t makes g come back). N = 200 000: the standard
  // error of a component is about 7.5 * 0.3 / sqrt(N) = 0.005; tolerance 0.03 (6 errors).
  const Tensor3 a = {{{-0.25, 0, 0}, {0, -0.25, 0}, {0, 0, 0.5}}};
  const Tensor3 b = {{{0.1, 0, 0.3}, {0, -0.2, 0}, {0.3, 0, 0.1}}};
  const Tensor3 g = {{{0.2, 0, 0.1}, {0, -0.2, 0}, {0.1, 0, 0}}};
  const double f0 = 3.0;
  std::mt19937_64 gen(20240617);
  std::vector<ContactSample> set;
  while (set.size() < 200000) {
    const auto n = on_sphere(gen);
    if (uniform(gen) * 1.5 > 1 + quadratic(a, n)) continue;  // 1 + a:nn <= 1.5
    ContactSample c = along(n[0], n[1], n[2], f0 * (1 + quadratic(b, n)));
    const double gnn = quadratic(g, n);
    for (int i = 0; i < 3; ++i)
      c.tangential_force[i] = f0 * (g[i][0] * n[0] + g[i][1] * n[1] + g[i][2] * n[2] - gnn * n[i]);
    set.push_back(c);
  }
  const FabricTensors t = fabric_tensors(set, a);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(t.ac[i][j], a[i][j], 0.03) << i << j;
      EXPECT_NEAR(t.an[i][j], b[i][j], 0.03) << i << j;
      EXPECT_NEAR(t.at[i][j], g[i][j], 0.03) << i << j;
    }
  EXPECT_NEAR(t.a_c, 1.5 * 0.5, 0.03);  // a_c = 1.5 a0
  EXPECT_NEAR(t.f0, f0, 0.03 * f0);     // tr chi_n = f0 (1 + tr b / 3)
}

TEST(FabricTensors, IsotropicRandomSetsStayBelowTheirSamplingBound) {
  // Uniform normals: 3/2 a^c:a^c is (56.25 / 5 / N) chi^2_5, RMS 7.5 / sqrt(N); the projected
  // a_c^2 N / 4 is chi^2_2 / 2, RMS 2 / sqrt(N). Bounds at 3 RMS (3-D, P(chi^2_5 > 45) ~ 1e-8)
  // and 2 sqrt(ln(1e6) / N) = 7.43 / sqrt(N) (2-D, P = 1e-6), for N = 1000, 4000, 16000.
  std::mt19937_64 gen(7);
  for (const std::size_t n : {1000u, 4000u, 16000u}) {
    std::vector<ContactSample> set;
    std::vector<double> theta;
    for (std::size_t k = 0; k < n; ++k) {
      const auto v = on_sphere(gen);
      set.push_back(along(v[0], v[1], v[2]));
      theta.push_back(projected_angle(set.back().normal, 0, 2));
    }
    const double root = std::sqrt(static_cast<double>(n));
    EXPECT_LT(std::abs(fabric_tensors(set, compression_z).a_c), 22.5 / root) << n;
    EXPECT_LT(planar_anisotropy(theta).a, 7.43 / root) << n;
  }
}

}  // namespace
}  // namespace quicksand::probes
