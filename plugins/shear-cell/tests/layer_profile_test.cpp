// The layer probes' stateless parts on states built by hand: sphere-slab volumes, bin solid
// fractions against the bulk packing fraction, the least-squares velocity fit on an imposed
// shear profile, the dilatancy sign on an imposed dilation, Kozeny-Carman and the rheology numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "quicksand/state/height_bins.hpp"
#include "layer_profile.hpp"
#include "rheology_numbers.hpp"

namespace quicksand::shear {
namespace {

constexpr double pi = std::numbers::pi;

// N spheres of radius 0.4-0.6 mm with centres uniform in a 10 x 10 mm box between z_lo and
// z_hi, velocity v(z) = (rate_x (z - z_lo), 0, rate_z (z - z_lo)) plus uniform noise of +-noise.
ParticleArrays random_layer(std::size_t n, double z_lo, double z_hi, double rate_x, double rate_z, double noise,
                            unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  ParticleArrays p;
  for (std::size_t i = 0; i < n; ++i) {
    ParticleSeed s;
    s.radius = 0.4e-3 + 0.2e-3 * u(rng);
    s.position[0] = 0.01 * u(rng), s.position[1] = 0.01 * u(rng);
    s.position[2] = z_lo + s.radius + (z_hi - z_lo - 2 * s.radius) * u(rng);
    const double h = s.position[2] - z_lo;
    s.velocity[0] = rate_x * h + noise * (2 * u(rng) - 1);
    s.velocity[1] = noise * (2 * u(rng) - 1);
    s.velocity[2] = rate_z * h + noise * (2 * u(rng) - 1);
    p.add(s, 2500);
  }
  return p;
}

TEST(SphereSlab, TheSlicesOfASphereSumToItsVolume) {
  const double r = 0.5e-3, whole = 4.0 / 3.0 * pi * r * r * r;
  const HeightBins bins{0.0, 2e-3, 7};  // bin edges that do not align with the sphere
  double sum = 0;
  for_each_bin_volume(bins, 0.83e-3, r, [&](std::size_t, double v) { sum += v; });
  EXPECT_NEAR(sum / whole, 1.0, 1e-14);  // the caps telescope: round-off only
  EXPECT_NEAR(sphere_slab_volume(0, r, 0, 1), 0.5 * whole, 1e-15 * whole);  // a hemisphere
  // A cap of height h = r/2: pi h^2 (3 r - h) / 3.
  const double h = 0.5 * r;
  EXPECT_NEAR(sphere_slab_volume(0, r, r - h, 1), pi * h * h * (3 * r - h) / 3, 1e-14 * whole);
}

TEST(LayerProfile, BinSolidFractionsIntegrateToTheBulkPackingFraction) {
  // 800 spheres wholly inside 0..20 mm: the height mean of the 13 bins' phi_s is their volume
  // over A H, exactly up to round-off (cap volumes; 13 bins cut most spheres).
  const auto p = random_layer(800, 0.0, 0.02, 0, 0, 0, 1);
  const HeightBins bins{0.0, 0.02, 13};
  const auto profile = measure_profile(p, bins, 1e-4, std::vector<std::size_t>(p.size(), 0), 3 * bins.width(), 0);
  double mean = 0, solid = 0;
  for (double phi : profile.solid_fraction) mean += phi / 13.0;
  for (std::size_t i = 0; i < p.size(); ++i) solid += 4.0 / 3.0 * pi * std::pow(p.radius[i], 3);
  EXPECT_NEAR(mean, solid / (1e-4 * 0.02), 1e-13);
}

TEST(LayerProfile, AUniformShearRecoversTheImposedSlope) {
  // v_x = 5/s * z, exact: least squares of exactly linear data returns the slope to round-off.
  const HeightBins bins{0.0, 0.02, 10};
  const auto exact = measure_profile(random_layer(2000, 0, 0.02, 5.0, 0, 0, 2), bins, 1e-4,
                                     std::vector<std::size_t>(2000, 0), 3 * bins.width(), 0.05 * bins.width());
  for (std::size_t k = 0; k < 10; ++k) {
    EXPECT_TRUE(exact.fitted[k]);
    EXPECT_NEAR(exact.shear_rate[k], 5.0, 1e-9) << k;
    EXPECT_NEAR(exact.volumetric_rate[k], 0.0, 1e-9) << k;
  }
  // With velocity noise of +-0.01 m/s (10 % of the top speed, sigma_v = 0.01/sqrt(3)): each
  // window of ~3/10 of 2000 particles and height spread ~6 mm/sqrt(12) fits the slope with a
  // standard error sigma_v / (sqrt(N_w) sigma_z) ~ 0.14/s (0.2/s in the edge bins' half
  // windows); 5 standard errors is 1.0/s. Measured: the largest error is 0.34/s (seed 3).
  const auto noisy = measure_profile(random_layer(2000, 0, 0.02, 5.0, 0, 0.01, 3), bins, 1e-4,
                                     std::vector<std::size_t>(2000, 0), 3 * bins.width(), 0.05 * bins.width());
  double worst = 0;
  for (std::size_t k = 0; k < 10; ++k) worst = std::max(worst, std::abs(noisy.shear_rate[k] - 5.0));
  EXPECT_LT(worst, 1.0);
  RecordProperty("largest_slope_error_1_s", std::to_string(worst));
}

TEST(LayerProfile, AnImposedDilationGivesPositiveDilatancy) {
  // v_x = 2/s z and v_z = +0.1/s z (the layer expands): volumetric rate -0.1/s in every bin;
  // after 0.01 s, eps_v = -1e-3 (dilation) and gamma = 0.02, so D = -eps_v/gamma = +0.05.
  // Compaction (v_z = -0.1/s z) gives D = -0.05. Exact data: round-off tolerances.
  for (const double rate_z : {0.1, -0.1}) {
    const HeightBins bins{0.0, 0.02, 8};
    const auto prof = measure_profile(random_layer(1000, 0, 0.02, 2.0, rate_z, 0, 4), bins, 1e-4,
                                      std::vector<std::size_t>(1000, 0), 3 * bins.width(), 0);
    StrainHistory h;
    h.advance(0.0, prof.volumetric_rate, prof.shear_rate);
    h.advance(0.01, prof.volumetric_rate, prof.shear_rate);
    EXPECT_NEAR(h.layer_shear(), 0.02, 1e-12);
    for (std::size_t k = 0; k < 8; ++k) {
      EXPECT_NEAR(h.volumetric[k], -rate_z * 0.01, 1e-12);
      EXPECT_NEAR(dilatancy(h.volumetric[k], h.layer_shear()), rate_z / 2.0, 1e-9);
    }
  }
}

TEST(KozenyCarman, TheProxyIsTheFormula) {
  // docs/theory.md §5's table (d = 1 mm, C_K = 180), to its 4 digits.
  EXPECT_NEAR(kozeny_carman(1e-3, 0.36, 180), 6.328e-10, 0.0005e-10);
  EXPECT_NEAR(kozeny_carman(1e-3, 0.40, 180), 9.877e-10, 0.0005e-10);
  EXPECT_NEAR(kozeny_carman(1e-3, 0.45, 150), 2.008e-9, 0.0005e-9);
  EXPECT_TRUE(std::isnan(kozeny_carman(1e-3, 1.0, 180)));  // an empty bin
  EXPECT_DOUBLE_EQ(finite_median({3, std::nan(""), 1, 2, 10}), 2.5);
}

TEST(RheologyNumbers, PhysicsMdSection8ByHand) {
  // d = 1 mm, rho_p = 2500, water (1e-3 Pa s), P' = 20 kPa, gamma_dot = 1/s:
  // I = 1e-3 sqrt(2500/2e4) = 3.5355e-4, I_v = 1e-3/2e4 = 5e-8, St = 2500e-6/1e-3 = 2.5.
  EXPECT_NEAR(inertial_number(1.0, 1e-3, 2500, 2e4), 1e-3 * std::sqrt(0.125), 1e-16);
  EXPECT_NEAR(viscous_number(1e-3, 1.0, 2e4), 5e-8, 1e-20);
  EXPECT_NEAR(stokes_number(1.0, 1e-3, 2500, 1e-3), 2.5, 1e-12);
  EXPECT_NEAR(viscous_number(1e-3, -0.1, 2e4), 5e-9, 1e-21);  // by magnitude
  EXPECT_TRUE(std::isnan(viscous_number(1e-3, 1.0, 0.0)));   // no skeleton
}

}  // namespace
}  // namespace quicksand::shear
