// The deposition kernels: the weights a particle spreads over the cells sum to 1 wherever it
// sits (so the deposited solid volume equals the particles' volume), and the smoothed kernel's
// weights are the exact cell integrals of the hat, reflected at a bounded axis' ends.
#include <gtest/gtest.h>

#include <random>

#include "deposit_kernels.hpp"

namespace quicksand::coupling {
namespace {

double total(const AxisWeights& w) {
  double s = 0;
  for (std::size_t k = 0; k < w.count; ++k) s += w.weight[k];
  return s;
}

// Rounding only: a few additions of numbers below 1.
constexpr double exact = 1e-14;

TEST(DepositKernels, WeightsSumToOneEverywhere) {
  const Axis periodic{-0.01, 0.003, 7, true}, bounded{0.002, 0.0025, 6, false};
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < 2000; ++n) {
    const double xp = periodic.origin + u(rng) * 0.021, xb = bounded.origin + u(rng) * 0.015;
    const double h = 0.0005 + 0.0085 * u(rng);  // from a sixth of a cell to past half the bounded length (7.5 mm)
    EXPECT_NEAR(total(centroid_weights(periodic, xp)), 1.0, exact);
    EXPECT_NEAR(total(smoothed_weights(periodic, xp, h)), 1.0, exact) << xp << " " << h;
    EXPECT_NEAR(total(smoothed_weights(bounded, xb, h)), 1.0, exact) << xb << " " << h;
  }
}

TEST(DepositKernels, HatWeightsAreTheCellIntegrals) {
  // Centre on a cell centre, half-width one cell: the hat puts 1/8, 3/4, 1/8 on the three
  // cells (integrals of the triangle over [-1.5,-0.5], [-0.5,0.5], [0.5,1.5] cell widths).
  const Axis a{0.0, 1.0, 10, true};
  const AxisWeights w = smoothed_weights(a, 4.5, 1.0);
  ASSERT_EQ(w.count, 3u);
  for (std::size_t k = 0; k < w.count; ++k) {
    const double expected = w.cell[k] == 4 ? 0.75 : 0.125;
    EXPECT_NEAR(w.weight[k], expected, exact) << "cell " << w.cell[k];
  }
  // Across the periodic seam: the same split, wrapped to cells 9, 0, 1.
  const AxisWeights seam = smoothed_weights(a, 0.5, 1.0);
  double on9 = 0;
  for (std::size_t k = 0; k < seam.count; ++k)
    if (seam.cell[k] == 9) on9 = seam.weight[k];
  EXPECT_NEAR(on9, 0.125, exact);
}

TEST(DepositKernels, ABoundReflectsWhatFallsBeyondIt) {
  // Centre on the lower bound, half-width one cell: half of the hat lies below and comes back
  // reflected, so the first cell gets twice the integral over [0, 1] of the half hat: 1.
  const Axis a{0.0, 1.0, 5, false};
  const AxisWeights w = smoothed_weights(a, 0.0, 1.0);
  ASSERT_EQ(w.count, 1u);
  EXPECT_EQ(w.cell[0], 0u);
  EXPECT_NEAR(w.weight[0], 1.0, exact);
}

}  // namespace
}  // namespace quicksand::coupling
