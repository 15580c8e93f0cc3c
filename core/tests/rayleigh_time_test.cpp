// Rayleigh time step against the worked examples of docs/theory.md §2.5.
#include "quicksand/dem/rayleigh_time.hpp"

#include <gtest/gtest.h>

namespace quicksand {
namespace {

double rayleigh_us(double radius, double youngs, double nu, double rho) {
  return 1e6 * dem::rayleigh_time(radius, rho, youngs / (2 * (1 + nu)), nu);
}

// The examples are quoted to three significant figures: the tolerance is half a unit of the last
// quoted digit (the rounding of the reference), nothing more.
TEST(RayleighTime, MatchesTheQuotedExamples) {
  EXPECT_NEAR(rayleigh_us(10e-3, 48e9, 0.2, 2800), 12.9, 0.05);     // glass, R = 10 mm
  EXPECT_NEAR(rayleigh_us(2.5e-3, 380e9, 0.23, 4000), 1.38, 0.005); // alumina, R = 2.5 mm
  EXPECT_NEAR(rayleigh_us(0.5e-3, 70e9, 0.25, 2500), 0.51, 0.005);  // glass, d = 1 mm
  EXPECT_NEAR(rayleigh_us(0.5e-3, 10e6, 0.25, 2500), 42.8, 0.05);   // same, softened E = 10 MPa
}

TEST(RayleighTime, ScalesWithRadiusAndInverseSquareRootOfStiffness) {
  const double base = dem::rayleigh_time(1e-3, 2500, 1e9, 0.3);
  EXPECT_DOUBLE_EQ(dem::rayleigh_time(2e-3, 2500, 1e9, 0.3), 2 * base);
  EXPECT_DOUBLE_EQ(dem::rayleigh_time(1e-3, 2500, 4e9, 0.3), 0.5 * base);
}

}  // namespace
}  // namespace quicksand
