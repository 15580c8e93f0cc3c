// Single-sphere drag: Schiller-Naumann and Dalla Valle (docs/theory.md §4.2, §4.5).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "drag_test_support.hpp"
#include "single_sphere_kernel.hpp"

namespace quicksand::drag {
namespace {

using namespace quicksand::drag::fixture;

// docs/theory.md §4.5: a 1 mm glass sphere (2500 kg/m^3) settles in water at 0.14595 m/s with
// C_D = 0.9211 under Schiller-Naumann (5 and 4 figures: 5e-5 and 5e-4 relative). The
// Archimedes number 14715 checks the inputs.
TEST(SchillerNaumann, GlassSphereSettlesAtTheReferenceSpeed) {
  const double buoyant_density = 2500.0 - water_density;
  EXPECT_NEAR(water_density * buoyant_density * 9.81 * std::pow(diameter, 3) /
                  (water_viscosity * water_viscosity),
              14715.0, 1e-9 * 14715.0);
  const double weight = buoyant_density * 9.81 * sphere_volume(diameter);
  const double u_t =
      terminal_speed([](double u) { return schiller_naumann_coefficient(water(1.0, u)); }, weight);
  EXPECT_NEAR(u_t, 0.14595, printed_tolerance(5) * 0.14595);
  const double re = reynolds_number(water_density, diameter, u_t, water_viscosity);
  EXPECT_NEAR(schiller_naumann_cd_re(re) / re, 0.9211, printed_tolerance(4) * 0.9211);
}

// At zero slip f is the Stokes drag 3 pi mu d, and Re = 0 is only the end of a continuous limit.
TEST(SchillerNaumann, StokesLimitAtZeroSlip) {
  const double stokes = 3.0 * std::numbers::pi * water_viscosity * diameter;
  EXPECT_NEAR(schiller_naumann_coefficient(water(1.0, 0.0)), stokes, 1e-15 * stokes);
  // 0.15 Re^0.687 = 3e-9 at Re = 1e-12.
  EXPECT_NEAR(schiller_naumann_coefficient(water(1.0, speed_at_reynolds(1e-12))), stokes,
              1e-8 * stokes);
}

// No voidage function: the fluid fraction does not enter.
TEST(SchillerNaumann, IgnoresTheFluidFraction) {
  EXPECT_DOUBLE_EQ(schiller_naumann_coefficient(water(0.4, 0.01)),
                   schiller_naumann_coefficient(water(1.0, 0.01)));
}

// Newton regime above Re = 1000: C_D = 0.44; the switch leaves a 0.4 % step (C_D(1000) = 0.4383).
TEST(SchillerNaumann, NewtonRegimeAboveReynolds1000) {
  EXPECT_DOUBLE_EQ(schiller_naumann_cd_re(2000.0), 0.44 * 2000.0);
  EXPECT_NEAR(schiller_naumann_cd_re(1000.0) / 1000.0, 0.4383, printed_tolerance(4) * 0.4383);
}

// Dalla Valle's C_D Re at Re = 0 is 4.8^2 = 23.04, 4 % below Stokes' 24.
TEST(DallaValle, ZeroReynoldsLimit) { EXPECT_DOUBLE_EQ(dalla_valle_cd_re(0.0), 4.8 * 4.8); }

}  // namespace
}  // namespace quicksand::drag
