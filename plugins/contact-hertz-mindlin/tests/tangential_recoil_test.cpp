// The Coulomb rule of the tangential spring (docs/conventions.md, "Contacts"): on sliding the
// spring is reset so that spring plus dashpot equals the cap, and it is discarded only when the
// dashpot alone exceeds the cap. Checked on the kernel itself, then on elastic and damped oblique
// impacts of Chung & Ooi's (2011) Test 4 (an alumina sphere on a rigid plane at 3.9 m/s) below and
// above the sliding transition, against an independent integration of the same contact law and
// against the rigid-body sliding result that Kharaz, Gorham & Salman (2001) measured above ~30
// degrees.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "hertz_mindlin_kernel.hpp"
#include "restitution.hpp"

namespace quicksand::contact {
namespace {

// ---- the rule, on the kernel ----------------------------------------------------------------

TEST(CoulombTangential, ElasticReverseSlipKeepsTheSpringAtTheCap) {
  // No dashpot; the stored spring pushes against a slip that has reversed (spring . v_t < 0) and
  // the normal force has fallen below what the spring needs: the spring unloads to the cap.
  double spring[3] = {1e-3, 0, 0}, out[3];
  const double v_t[3] = {-0.1, 0, 0}, kt = 1000, mu = 0.5, fn = 1.0;
  coulomb_tangential(spring, v_t, kt, 0.0, mu, fn, out);
  EXPECT_DOUBLE_EQ(out[0], -0.5);     // mu F_n against the spring's stretch
  EXPECT_DOUBLE_EQ(spring[0], 5e-4);  // kt |spring| = mu F_n: kept, not zeroed
}

TEST(CoulombTangential, DashpotBelowTheCapKeepsSpringPlusDashpotAtTheCap) {
  double spring[3] = {1e-3, 0, 0}, out[3];
  const double v_t[3] = {-0.1, 0, 0}, kt = 1000, ct = 2, mu = 0.5, fn = 1.0;
  coulomb_tangential(spring, v_t, kt, ct, mu, fn, out);
  EXPECT_DOUBLE_EQ(out[0], -0.5);
  EXPECT_NEAR(-kt * spring[0] - ct * v_t[0], out[0], 1e-15);  // -0.7 + 0.2
  EXPECT_NEAR(spring[0], 7e-4, 1e-18);
}

TEST(CoulombTangential, DashpotAloneOverTheCapDiscardsTheSpring) {
  double spring[3] = {-2e-4, 0, 0}, out[3];
  const double v_t[3] = {0.1, 0, 0}, kt = 1000, ct = 10, mu = 0.5, fn = 1.0;  // dashpot 1 N > 0.5 N
  coulomb_tangential(spring, v_t, kt, ct, mu, fn, out);
  EXPECT_DOUBLE_EQ(out[0], -0.5);
  EXPECT_EQ(spring[0], 0.0);
}

TEST(HertzMindlinKernel, TangentialStiffnessIsMindlinsAsInMfix) {
  // A first step of stick: F_t = -k_t v_t dt with k_t = 8 G* sqrt(R* delta), which is MFIX-DEM's
  // HERT_KT = 8 sqrt(R*) G* times sqrt(delta) (docs/theory.md §2.3); (16/3) G* a is its own option.
  const double g_star = 2e7, r = 2.5e-4, delta = 1e-6, step = 1e-7;
  for (double factor : {8.0, 16.0 / 3.0}) {
    const HertzMindlinCoefficients c{5e7, g_star, 0.5, 0.0, factor};
    double spring[3] = {0, 0, 0};
    const ContactInput in{delta, {0, 0, 1}, {step, 0, 0}, r, 1e-6, 1.0, {step, 0, 0}};  // v_t dt = 0.1 um along x
    const ContactOutput f = hertz_mindlin(in, c, spring);
    EXPECT_NEAR(f.tangential[0], -factor * g_star * std::sqrt(r * delta) * step, 1e-15) << factor;
  }
}

// ---- oblique impacts ------------------------------------------------------------------------

// Chung & Ooi (2011) Test 4: alumina, R = 2.5 mm, E = 380 GPa, nu = 0.23, rho = 4000 kg/m^3,
// mu = 0.092, on a rigid plane (E* = E/(1 - nu^2), G* = G/(2 - nu)), resultant speed 3.9 m/s.
struct Alumina {
  static constexpr double radius = 2.5e-3, density = 4000, youngs = 3.8e11, poisson = 0.23, friction = 0.092;
  static constexpr double speed = 3.9;
  static double mass() { return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius; }
  static double inertia() { return 0.4 * mass() * radius * radius; }
  static double shear() { return youngs / (2 * (1 + poisson)); }
  static double e_star() { return youngs / (1 - poisson * poisson); }
  static double g_star() { return shear() / (2 - poisson); }
  static double rayleigh() { return std::numbers::pi * radius * std::sqrt(density / shear()) / (0.1631 * poisson + 0.8766); }
};

struct Rebound {
  double vx = 0, vz = 0, spin = 0;  ///< after separation: m/s, m/s, rad/s (about y)
  double energy_in = 0, energy_out = 0;  ///< kinetic, translational + rotational, J
  int slip_steps = 0;
  /// Work of the spring's stiffness change, sum of (k_t' - k_t)|s|^2 / 2 (k_t grows and shrinks
  /// with the overlap, so an incremental spring is not conservative even without sliding), J.
  double stiffness_work = 0;
  /// What the law dissipates on sliding without a dashpot: k_t (|s_trial|^2 - (mu F_n / k_t)^2) / 2
  /// summed over the sliding steps, J.
  double slip_dissipation = 0;
};

double kinetic(double vx, double vz, double w) {
  return 0.5 * Alumina::mass() * (vx * vx + vz * vz) + 0.5 * Alumina::inertia() * w * w;
}

// The production kernel on a sphere touching the plane z = 0 at angle `theta` (rad, from the
// normal), integrated as the coupled loop does (velocity Verlet, the wall contact's geometry) but with
// the dashpots on the half-step velocity (/run/dem/dashpot_velocity "half_step"; the end-of-step
// estimate is checked by DampedContact.* in tests/analytic): both converge to the same law.
Rebound production(double theta, double e, double mu, double dt) {
  const HertzMindlinCoefficients c{Alumina::e_star(), Alumina::g_star(), mu,
                                   e < 1 ? hertz_damping(e, DampingForm::restitution) : 0.0, 8.0};
  const double m = Alumina::mass(), inertia = Alumina::inertia(), r = Alumina::radius;
  double z = r, vx = Alumina::speed * std::sin(theta), vz = -Alumina::speed * std::cos(theta), w = 0;
  double spring[3] = {0, 0, 0}, fx = 0, fz = 0, ty = 0, kt_before = 0;
  Rebound out;
  out.energy_in = kinetic(vx, vz, w);
  bool touched = false;
  for (int step = 0; step < 1000000; ++step) {
    vx += 0.5 * dt * fx / m, vz += 0.5 * dt * fz / m, w += 0.5 * dt * ty / inertia;
    z += dt * vz;
    fx = fz = ty = 0;
    if (z < r) {
      touched = true;
      // As contact_loop.hpp: normal from the particle into the wall, lever arm z, spin (z w) x n.
      ContactInput in{r - z, {0, 0, -1}, {vx - z * w, 0, vz}, r, m, dt, {vx - z * w, 0, vz}};
      const double kt = 8 * c.g_star * std::sqrt(r * (r - z)), trial = spring[0] + (vx - z * w) * dt;
      const double before = spring[0];
      const ContactOutput f = hertz_mindlin(in, c, spring);
      out.stiffness_work += 0.25 * (kt - kt_before) * (before * before + spring[0] * spring[0]);  // trapezoidal
      kt_before = kt;
      const bool slides = std::abs(std::hypot(f.tangential[0], f.tangential[1]) - mu * f.normal_force) < 1e-12 * f.normal_force;
      out.slip_steps += slides;
      if (slides) out.slip_dissipation += 0.5 * (kt * trial * trial - mu * f.normal_force * mu * f.normal_force / kt);
      fx = f.tangential[0], fz = f.normal_force, ty = -z * f.tangential[0];
    } else {
      out.stiffness_work -= 0.5 * kt_before * spring[0] * spring[0];  // k_t drops to 0 at separation
      spring[0] = spring[1] = spring[2] = 0;
      kt_before = 0;
      if (touched) break;
    }
    vx += 0.5 * dt * fx / m, vz += 0.5 * dt * fz / m, w += 0.5 * dt * ty / inertia;
  }
  out.vx = vx, out.vz = vz, out.spin = w;
  out.energy_out = kinetic(vx, vz, w);
  return out;
}

// The same contact law written out independently in scalar form (x-z plane), integrated with
// symplectic Euler at a step `dt`: s += v_c dt; F = -k_t s - c_t v_c; capped at mu F_n with the
// spring reset to (F + c_t v_c)/(-k_t), or to zero where c_t |v_c| alone exceeds the cap.
Rebound reference(double theta, double e, double mu, double dt) {
  const double m = Alumina::mass(), inertia = Alumina::inertia(), r = Alumina::radius;
  const double alpha = e < 1 ? hertz_damping(e, DampingForm::restitution) : 0.0;
  double z = r, vx = Alumina::speed * std::sin(theta), vz = -Alumina::speed * std::cos(theta), w = 0, s = 0;
  Rebound out;
  out.energy_in = kinetic(vx, vz, w);
  for (bool touched = false;;) {
    const double delta = r - z;
    if (delta <= 0 && touched) break;
    double fn = 0, ft = 0;
    if (delta > 0) {
      touched = true;
      const double a = std::sqrt(r * delta);                       // contact radius
      const double k_secant = 4.0 / 3.0 * Alumina::e_star() * a;   // F = k_secant delta
      const double cn = alpha * std::sqrt(m * k_secant);            // alpha sqrt(m k) delta^(1/4)
      fn = std::max(0.0, k_secant * delta - cn * vz);
      const double kt = 8 * Alumina::g_star() * a, ct = alpha * std::sqrt(m * kt / 1.5);
      const double vc = vx - z * w;  // contact-point slip velocity
      s += vc * dt;
      ft = -kt * s - ct * vc;
      if (std::abs(ft) > mu * fn) {
        ft = std::copysign(mu * fn, ft);
        s = ct * std::abs(vc) > mu * fn ? 0.0 : -(ft + ct * vc) / kt;
      }
    } else {
      s = 0;
    }
    vx += dt * ft / m, vz += dt * fn / m, w += dt * (-z * ft) / inertia;
    z += dt * vz;
  }
  out.vx = vx, out.vz = vz, out.spin = w;
  out.energy_out = kinetic(vx, vz, w);
  return out;
}

constexpr double degree = std::numbers::pi / 180;

// Rigid-body sliding (docs/theory.md §2.6): |omega'| = 2.5 mu (1 + e) v_n / R; positive about y
// here (v_t > 0 along x, friction along -x at the contact point below the centre).
double sliding_spin(double theta, double e) {
  return 2.5 * Alumina::friction * (1 + e) * Alumina::speed * std::cos(theta) / Alumina::radius;
}

struct ImpactCase {
  double angle_deg, e;
};

class ObliqueImpact : public ::testing::TestWithParam<ImpactCase> {};

TEST_P(ObliqueImpact, MatchesAnIndependentIntegrationOfTheSameLaw) {
  // The production step is 0.02 Rayleigh times (about 220 steps per contact), the reference's
  // 0.0005 (symplectic Euler, first order: its own error is below 1e-3 of the rebound there).
  // Both converge to the same law; 1 % of the incoming spin scale covers both integrations.
  const auto [angle, e] = GetParam();
  const double theta = angle * degree;
  const Rebound a = production(theta, e, Alumina::friction, 0.02 * Alumina::rayleigh());
  const Rebound b = reference(theta, e, Alumina::friction, 0.0005 * Alumina::rayleigh());
  const double spin_scale = std::abs(sliding_spin(0, e));
  const double vt = Alumina::speed * std::sin(theta), vn = Alumina::speed * std::cos(theta);
  EXPECT_NEAR(a.spin, b.spin, 0.01 * spin_scale) << angle;
  EXPECT_NEAR(a.vx, b.vx, 0.01 * vt) << angle;
  EXPECT_NEAR(a.vz, b.vz, 0.002 * vn) << angle;
}

// Below the rigid-body transition (tan theta = 3.5 mu (1 + e): 32.8 degrees at e = 1) the contact
// sticks and recoils: the cases the old rule got wrong (the spin at 20 degrees, e = 1, was 375
// rad/s against 508). Above it, gross sliding.
INSTANTIATE_TEST_SUITE_P(ChungOoiTest4, ObliqueImpact,
                         ::testing::Values(ImpactCase{5, 1.0}, ImpactCase{10, 1.0}, ImpactCase{20, 1.0},
                                           ImpactCase{30, 1.0}, ImpactCase{45, 1.0}, ImpactCase{10, 0.98},
                                           ImpactCase{20, 0.98}, ImpactCase{60, 0.98}, ImpactCase{10, 0.5},
                                           ImpactCase{45, 0.5}),
                         [](const ::testing::TestParamInfo<ImpactCase>& p) {
                           return "deg" + std::to_string(static_cast<int>(p.param.angle_deg)) + "_e" +
                                  std::to_string(static_cast<int>(std::lround(100 * p.param.e)));
                         });

TEST(ObliqueImpactSliding, FollowsRigidBodySlidingAboveTheTransition) {
  // Kharaz et al. (2001) found the rebound of these spheres on the rigid-body sliding branch
  // above about 30 degrees; with Mindlin compliance only the first steps stick: 1 %.
  for (double angle : {45.0, 60.0, 75.0}) {
    const Rebound a = production(angle * degree, 0.98, Alumina::friction, 0.02 * Alumina::rayleigh());
    EXPECT_NEAR(a.spin, sliding_spin(angle * degree, 0.98), 0.01 * std::abs(sliding_spin(angle * degree, 0.98)))
        << angle;
  }
}

// The energy balance of an elastic (e = 1) impact: kinetic energy out - in = the stiffness work
// - what the sliding dissipates. Velocity Verlet keeps the energy to ~(dt/t_c)^2 of it; the
// bookkeeping's own sums (trapezoidal stiffness work, instantaneous slips) are first order in dt:
// 0.5 % of the dissipated energy at 2200 steps per contact, 5 % at 220, where the rebound itself
// has converged. So the sliding cases run at 0.002 Rayleigh times, within 1e-4 of the incoming
// energy plus 1 % of the balance.
void expect_balance(const Rebound& a, double angle) {
  const double expected = a.stiffness_work - a.slip_dissipation;
  EXPECT_NEAR(a.energy_out - a.energy_in, expected, 1e-4 * a.energy_in + 0.01 * std::abs(expected)) << angle;
}

TEST(ObliqueImpactEnergy, ElasticImpactLosesNothingWithoutSliding) {
  // A friction coefficient that no impact here reaches: no step slides, nothing is dissipated,
  // and the only change is the stiffness work (a gain of 0.02-0.5 % of the energy here).
  for (double angle : {10.0, 30.0, 60.0}) {
    const Rebound a = production(angle * degree, 1.0, 10.0, 0.02 * Alumina::rayleigh());
    EXPECT_EQ(a.slip_steps, 0) << angle;
    EXPECT_EQ(a.slip_dissipation, 0.0);
    expect_balance(a, angle);
  }
}

TEST(ObliqueImpactEnergy, ElasticFrictionalImpactLosesOnlyWhatSlidingDissipates) {
  // mu = 0.092 below the transition: the contact sticks, slides and recoils. The spring that the
  // old rule discarded on recoil took its stored energy with it, beyond what sliding dissipates
  // (21 % more loss at 20 degrees, 8 times the balance at 5).
  for (double angle : {5.0, 10.0, 20.0, 30.0}) {
    const Rebound a = production(angle * degree, 1.0, Alumina::friction, 0.002 * Alumina::rayleigh());
    EXPECT_GT(a.slip_steps, 0) << angle;
    expect_balance(a, angle);
  }
}

}  // namespace
}  // namespace quicksand::contact
