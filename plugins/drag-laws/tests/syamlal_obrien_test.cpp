// Syamlal-O'Brien against the known answers of docs/theory.md §4.3 and §4.5 (1 mm sphere in water).
#include <gtest/gtest.h>

#include <cmath>

#include "drag_test_support.hpp"
#include "syamlal_obrien_kernel.hpp"

namespace quicksand::drag {
namespace {

using namespace quicksand::drag::fixture;

struct TableRow {
  double eps;
  double re;
  double velocity_ratio;  // V_r
  int velocity_ratio_figures;
  double beta_over_eps_s;  // kg/(m^3 s)
  int beta_figures;
};

// docs/theory.md §4.3, the table of worked values: all 12 rows, with the figures each value is
// printed to.
constexpr TableRow so_table[] = {
    {0.40, 1e-8, 0.022518, 5, 3.070e5, 4}, {0.40, 1e-2, 0.02735, 4, 2.944e5, 4},
    {0.40, 0.1, 0.04768, 4, 2.053e5, 4},   {0.40, 1.0, 0.10457, 5, 1.306e5, 4},
    {0.40, 10.0, 0.19284, 5, 1.356e5, 4},  {0.40, 100.0, 0.23897, 5, 3.928e5, 4},
    {0.45, 0.1, 0.05963, 4, 1.785e5, 4},   {0.60, 0.1, 0.13337, 5, 9.641e4, 4},
    {0.85, 0.1, 0.51188, 5, 3.212e4, 4},   {0.86, 0.1, 0.53707, 5, 3.089e4, 4},
    {1.00, 0.1, 1.0, 15, 1.874e4, 4},      {1.00, 10.0, 1.0, 15, 3.460e4, 4},
};

// The table is printed to 4 or 5 figures, so each value must agree to half a unit in its last
// figure (printed_tolerance); "V_r = 1" at eps = 1 is exact (A = B = 1), to rounding.
TEST(SyamlalOBrien, MatchesTheKnownAnswerTable) {
  const SyamlalOBrienConstants mfix{};
  for (const auto& row : so_table) {
    SCOPED_TRACE(::testing::Message() << "eps " << row.eps << ", Re " << row.re);
    const double v_r = syamlal_obrien_velocity_ratio(row.eps, row.re, mfix);
    EXPECT_NEAR(v_r, row.velocity_ratio,
                printed_tolerance(row.velocity_ratio_figures) * row.velocity_ratio);
    const double beta =
        syamlal_obrien_beta_over_eps_s(water(row.eps, speed_at_reynolds(row.re)), mfix);
    EXPECT_NEAR(beta, row.beta_over_eps_s,
                printed_tolerance(row.beta_figures) * row.beta_over_eps_s);
  }
}

// "At eps_g = 1, V_r = 1 exactly" (to the rounding of A - 0.06 Re + sqrt(...), which cancels
// 0.06 Re = 6000 at Re = 1e5), and V_r -> A as Re -> 0 (the table's "(= A)").
TEST(SyamlalOBrien, VelocityRatioLimits) {
  const SyamlalOBrienConstants mfix{};
  for (double re : {0.0, 1e-3, 1.0, 1e3, 1e5})
    EXPECT_NEAR(syamlal_obrien_velocity_ratio(1.0, re, mfix), 1.0, 1e-10);
  EXPECT_DOUBLE_EQ(syamlal_obrien_velocity_ratio(0.4, 0.0, mfix), syamlal_obrien_a(0.4));
}

// docs/theory.md §4.3: 0.8 x 0.85^1.28 = 0.64975 against 0.85^2.65 = 0.65007 (5 figures each).
// Across 0.85 beta/eps_s jumps by less than 1e-3: B jumps by 4.9e-4 relative, and beta ~ V_r^-2
// with V_r -> B at high Re, so the jump is at most twice B's.
TEST(SyamlalOBrien, NearlyContinuousAtTheBranchPoint) {
  const SyamlalOBrienConstants mfix{};
  const double above = std::nextafter(0.85, 1.0);
  EXPECT_NEAR(syamlal_obrien_b(0.85, mfix), 0.64975, printed_tolerance(5) * 0.64975);
  EXPECT_NEAR(syamlal_obrien_b(above, mfix), 0.65007, printed_tolerance(5) * 0.65007);
  for (double re : {0.0, 0.1, 10.0, 1000.0}) {
    const double below_beta =
        syamlal_obrien_beta_over_eps_s(water(0.85, speed_at_reynolds(re)), mfix);
    const double above_beta =
        syamlal_obrien_beta_over_eps_s(water(above, speed_at_reynolds(re)), mfix);
    EXPECT_LT(std::abs(above_beta / below_beta - 1.0), 1e-3) << "Re " << re;
  }
  // With d1 = 1.28 + ln(c1)/ln(0.85) (the schema's hint) B is continuous to rounding.
  const SyamlalOBrienConstants matched{0.8, 1.28 + std::log(0.8) / std::log(0.85)};
  EXPECT_NEAR(syamlal_obrien_b(above, matched), syamlal_obrien_b(0.85, matched), 1e-12);
}

// docs/theory.md §4.3: k = 8.69e-10 m^2 at eps 0.40 as Re -> 0 (3 figures), and the closed form
// d^2 eps^5.14 / (17.28 (1 - eps)). The closed form is the limit of the drag law itself: at
// Re = 1e-12 the Dalla Valle sqrt(Re) term still lowers k by 2 (0.63/4.8) sqrt(Re/A) = 1.7e-6.
TEST(SyamlalOBrien, SlowFlowPermeability) {
  const SyamlalOBrienConstants mfix{};
  const double eps = 0.40;
  const double k = syamlal_obrien_slow_flow_permeability(eps, diameter);
  EXPECT_NEAR(k, 8.69e-10, printed_tolerance(3) * 8.69e-10);
  EXPECT_DOUBLE_EQ(k, diameter * diameter * std::pow(eps, 5.14) / (17.28 * (1.0 - eps)));
  const double beta =
      (1.0 - eps) * syamlal_obrien_beta_over_eps_s(water(eps, speed_at_reynolds(1e-12)), mfix);
  EXPECT_NEAR(water_viscosity * eps * eps / beta, k, 3e-6 * k);
  EXPECT_TRUE(std::isinf(syamlal_obrien_slow_flow_permeability(1.0, diameter)));
}

// docs/theory.md §4.3: the implied permeability is rate dependent, 1.30e-9 at Re = 0.1 and 2.04e-9
// at Re = 1 (3 figures), and beta/eps_s = 3.158e5 at Re = 1e-3 (4 figures).
TEST(SyamlalOBrien, RateDependentPermeability) {
  const SyamlalOBrienConstants mfix{};
  const auto k_at = [&](double re) {
    const double beta =
        0.6 * syamlal_obrien_beta_over_eps_s(water(0.4, speed_at_reynolds(re)), mfix);
    return water_viscosity * 0.16 / beta;
  };
  EXPECT_NEAR(k_at(0.1), 1.30e-9, printed_tolerance(3) * 1.30e-9);
  EXPECT_NEAR(k_at(1.0), 2.04e-9, printed_tolerance(3) * 2.04e-9);
  const double beta = syamlal_obrien_beta_over_eps_s(water(0.4, speed_at_reynolds(1e-3)), mfix);
  EXPECT_NEAR(beta, 3.158e5, printed_tolerance(4) * 3.158e5);
}

// docs/theory.md §4.5: at eps = 1 Syamlal-O'Brien is Dalla Valle, and a 1 mm glass sphere (2500
// kg/m^3) settles in water at 0.13410 m/s (5 figures, so 5e-5 relative).
TEST(SyamlalOBrien, SingleSphereSettlesAtTheDallaValleSpeed) {
  const SyamlalOBrienConstants mfix{};
  const double weight = (2500.0 - water_density) * 9.81 * sphere_volume(diameter);
  const double u_t = terminal_speed(
      [&](double u) {
        return coefficient_from_beta_over_eps_s(syamlal_obrien_beta_over_eps_s(water(1.0, u), mfix),
                                                diameter);
      },
      weight);
  EXPECT_NEAR(u_t, 0.13410, printed_tolerance(5) * 0.13410);
  const double re = reynolds_number(water_density, diameter, u_t, water_viscosity);
  EXPECT_NEAR(dalla_valle_cd_re(re) / re, 1.0910, printed_tolerance(5) * 1.0910);  // C_D at u_t
}

}  // namespace
}  // namespace quicksand::drag
