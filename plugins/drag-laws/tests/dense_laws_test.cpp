// The dense-bed laws at docs/theory.md §4.4's cross-model reference point (1 mm sphere in water,
// eps 0.4, |u| = 1 mm/s), and Gidaspow against Ergun and Kozeny-Carman (docs/theory.md §5).
#include <gtest/gtest.h>

#include <cmath>

#include "beetstra_kernel.hpp"
#include "di_felice_kernel.hpp"
#include "drag_test_support.hpp"
#include "gidaspow_kernel.hpp"
#include "koch_hill_kernel.hpp"
#include "syamlal_obrien_kernel.hpp"
#include "wen_yu_kernel.hpp"

namespace quicksand::drag {
namespace {

using namespace quicksand::drag::fixture;

const DragInput reference_point = water(0.4, 1e-3);

// Each value below is printed to 4 or 5 figures: it must agree to half a unit in its last figure.
TEST(CrossModelReferencePoint, Gidaspow) {
  EXPECT_NEAR(gidaspow_beta_over_eps_s(reference_point), 2.2675e5, printed_tolerance(5) * 2.2675e5);
  EXPECT_DOUBLE_EQ(gidaspow_beta_over_eps_s(reference_point),
                   ergun_beta_over_eps_s(reference_point));
}

TEST(CrossModelReferencePoint, WenYu) {
  EXPECT_NEAR(wen_yu_beta_over_eps_s(reference_point), 2.2040e5, printed_tolerance(5) * 2.2040e5);
}

TEST(CrossModelReferencePoint, Beetstra) {
  EXPECT_NEAR(beetstra_dimensionless_drag(0.4, 0.4), 37.85,
              printed_tolerance(4) * 37.85);  // Re = eps Re_p = 0.4
  EXPECT_NEAR(beetstra_beta_over_eps_s(reference_point), 2.7251e5, printed_tolerance(5) * 2.7251e5);
}

// The code gives 2.700746e5, which rounds to 2.7007e5 where docs/theory.md §4.4 prints 2.7008e5:
// one unit in the fifth figure (2e-5 relative), inside the 5e-5 that 5 figures allow, and reported.
TEST(CrossModelReferencePoint, KochHill) {
  EXPECT_NEAR(koch_hill_dimensionless_drag(0.6, 0.2), 93.78,
              printed_tolerance(4) * 93.78);  // Re = eps Re_p / 2
  EXPECT_NEAR(koch_hill_beta_over_eps_s(reference_point), 2.7008e5,
              printed_tolerance(5) * 2.7008e5);
}

TEST(CrossModelReferencePoint, SyamlalOBrien) {
  const SyamlalOBrienConstants mfix{};
  EXPECT_NEAR(syamlal_obrien_velocity_ratio(0.4, 1.0, mfix), 0.10457,
              printed_tolerance(5) * 0.10457);
  EXPECT_NEAR(syamlal_obrien_beta_over_eps_s(reference_point, mfix), 1.3064e5,
              printed_tolerance(5) * 1.3064e5);
}

// docs/theory.md §4.4's Di Felice example: Re_p = 0.4, C_D0 = 67.56, chi = 3.593, F_d = 1.142e-7 N,
// F_d/(|u| V_p) = 2.180e5, each to the figures printed.
TEST(CrossModelReferencePoint, DiFelice) {
  const double re_p = 0.4 * reynolds_number(water_density, diameter, 1e-3, water_viscosity);
  EXPECT_NEAR(re_p, 0.4, 1e-12);
  EXPECT_NEAR(dalla_valle_cd_re(re_p) / re_p, 67.56, printed_tolerance(4) * 67.56);
  EXPECT_NEAR(di_felice_exponent(re_p), 3.593, printed_tolerance(4) * 3.593);
  const double f = di_felice_coefficient(reference_point);
  EXPECT_NEAR(f * 1e-3, 1.142e-7, printed_tolerance(4) * 1.142e-7);
  EXPECT_NEAR(f / sphere_volume(diameter), 2.180e5, printed_tolerance(4) * 2.180e5);
}

// docs/theory.md §5: Gidaspow's dense branch implies Kozeny-Carman with C = 150, k = eps^3 d^2 /
// (150 (1 - eps)^2): 7.594e-10, 1.185e-9, 2.008e-9 m^2 at n = 0.36, 0.40, 0.45 (4 figures). The
// law's k = mu eps^2 / beta at Re = 1e-8 carries the Ergun inertial term, 1.75 Re eps /
// (150 (1 - eps)) < 1e-10 relative, so the closed form must hold to 1e-9.
TEST(Gidaspow, SlowFlowPermeabilityIsKozenyCarman150) {
  struct Row {
    double eps;
    double k;
  };
  for (const Row row : {Row{0.36, 7.594e-10}, Row{0.40, 1.185e-9}, Row{0.45, 2.008e-9}}) {
    const double slip = speed_at_reynolds(1e-8);
    const double beta = (1.0 - row.eps) * gidaspow_beta_over_eps_s(water(row.eps, slip));
    const double k = water_viscosity * row.eps * row.eps / beta;
    EXPECT_NEAR(k, row.k, printed_tolerance(4) * row.k) << "eps " << row.eps;
    const double kozeny_carman =
        std::pow(row.eps, 3) * diameter * diameter / (150.0 * std::pow(1.0 - row.eps, 2));
    EXPECT_NEAR(k, kozeny_carman, 1e-9 * kozeny_carman) << "eps " << row.eps;
  }
}

// docs/theory.md §5: Ergun's -dP/dz at U = 1 mm/s in water: 1340.9, 860.16, 508.5 Pa/m at n = 0.36,
// 0.40, 0.45 (figures as printed). Steady seepage gives -dP/dz = beta U / eps^2 (docs/theory.md
// §4.1) with the interstitial slip U/eps, so this checks the beta/eps_s convention of the Ergun
// branch.
TEST(Gidaspow, ErgunPressureGradientOfSteadySeepage) {
  struct Row {
    double eps;
    double gradient;
    int figures;
  };
  const double superficial = 1e-3;
  for (const Row row : {Row{0.36, 1340.9, 5}, Row{0.40, 860.16, 5}, Row{0.45, 508.5, 4}}) {
    const double beta =
        (1.0 - row.eps) * gidaspow_beta_over_eps_s(water(row.eps, superficial / row.eps));
    const double gradient = beta * superficial / (row.eps * row.eps);
    EXPECT_NEAR(gradient, row.gradient, printed_tolerance(row.figures) * row.gradient)
        << "eps " << row.eps;
  }
}

// The blend weight is 1/2 at the switch point, so the blended law is the mean of Ergun and Wen-Yu
// there, and it tends to the switched law away from it (arctan(262.5 x)/pi + 1/2 -> 0 or 1).
TEST(Gidaspow, BlendIsTheMeanAtTheSwitchAndTheSwitchAwayFromIt) {
  const DragInput at_switch = water(0.8, 1e-3);
  EXPECT_DOUBLE_EQ(gidaspow_blend_weight(0.8), 0.5);
  const double mean = 0.5 * (ergun_beta_over_eps_s(at_switch) + wen_yu_beta_over_eps_s(at_switch));
  EXPECT_NEAR(gidaspow_blend_beta_over_eps_s(at_switch), mean, 1e-12 * mean);
  // At eps = 0.4 the Wen-Yu weight is 0.0030 and Wen-Yu is within 3 % of Ergun (2.2040e5 vs
  // 2.2675e5), so the blend is within 1e-4 of Ergun.
  const DragInput dense = water(0.4, 1e-3);
  EXPECT_NEAR(gidaspow_blend_weight(0.4), 0.0030, 1e-4);
  EXPECT_NEAR(gidaspow_blend_beta_over_eps_s(dense) / ergun_beta_over_eps_s(dense), 1.0, 1e-4);
}

// Koch-Hill is continuous in Re at its transitions Re_t1 (phi <= 0.01) and Re_t2 (phi > 0.01):
// the two branches there differ only by rounding.
TEST(KochHill, ContinuousAtItsReynoldsTransitions) {
  for (double phi : {0.005, 0.01}) {
    const KochHillTerms t = koch_hill_terms(phi);
    const double re_t1 = (t.f2 - 1.0) / (3.0 / 8.0 - t.f3);
    EXPECT_NEAR(koch_hill_dimensionless_drag(phi, re_t1 * (1 + 1e-12)),
                koch_hill_dimensionless_drag(phi, re_t1), 1e-9)
        << "phi " << phi;
  }
  for (double phi : {0.02, 0.09, 0.2, 0.39, 0.5}) {
    const KochHillTerms t = koch_hill_terms(phi);
    const double re_t2 =
        (t.f3 + std::sqrt(t.f3 * t.f3 - 4.0 * t.f1 * (t.f0 - t.f2))) / (2.0 * t.f1);
    const double low = t.f0 + t.f1 * re_t2 * re_t2;
    const double high = t.f2 + t.f3 * re_t2;
    EXPECT_NEAR(low / high, 1.0, 1e-12) << "phi " << phi;
  }
}

}  // namespace
}  // namespace quicksand::drag
