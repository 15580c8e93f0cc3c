// Velocity Verlet against closed-form answers: exact for constant acceleration; for a harmonic
// oscillator its positions follow x_n = cos(n theta), cos(theta) = 1 - (omega dt)^2 / 2, exactly.
#include "quicksand/dem/velocity_verlet.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace quicksand {
namespace {

ParticleArrays one_particle(double z, double vz) {
  ParticleArrays p;
  ParticleSeed s;
  s.position[2] = z;
  s.velocity[2] = vz;
  s.radius = 0.5e-3;
  p.add(s, 2500.0);
  return p;
}

void step(ParticleArrays& p, const std::array<double, 3>& g, double dt, double k) {
  dem::half_kick(p, g, dt);
  dem::drift(p, dt);
  p.clear_forces();
  p.fz[0] = -k * p.z[0];
  dem::half_kick(p, g, dt);
}

TEST(VelocityVerlet, IsExactForConstantAcceleration) {
  auto p = one_particle(1.0, 2.0);
  const std::array<double, 3> g = {0, 0, -9.81};
  const double dt = 1e-3;
  const int n = 1000;
  for (int i = 0; i < n; ++i) step(p, g, dt, 0.0);
  const double t = n * dt;
  // Only rounding accumulates over 1000 steps: a few ulps per step of O(1) values.
  EXPECT_NEAR(p.z[0], 1.0 + 2.0 * t - 0.5 * 9.81 * t * t, 1e-12);
  EXPECT_NEAR(p.vz[0], 2.0 - 9.81 * t, 1e-12);
}

TEST(VelocityVerlet, HarmonicOscillatorFollowsTheDiscreteSolution) {
  auto p = one_particle(1.0, 0.0);
  const double omega = 2 * std::numbers::pi, dt = 0.05;  // omega dt = 0.314: a coarse step
  const double k = p.mass[0] * omega * omega;
  const double theta = std::acos(1 - 0.5 * (omega * dt) * (omega * dt));
  p.fz[0] = -k * p.z[0];  // the force of the initial configuration, as the loop computes it
  for (int n = 1; n <= 1000; ++n) {
    step(p, {0, 0, 0}, dt, k);
    ASSERT_NEAR(p.z[0], std::cos(n * theta), 1e-11) << "step " << n;  // rounding only
  }
  // The scheme is symplectic: the discrete energy is bounded, within (omega dt)^2 / 4 of 1/2.
  const double energy = 0.5 * p.vz[0] * p.vz[0] / (omega * omega) + 0.5 * p.z[0] * p.z[0];
  EXPECT_NEAR(energy, 0.5, 0.25 * (omega * dt) * (omega * dt));
}

TEST(VelocityVerlet, LeavesFrozenParticlesAlone) {
  auto p = one_particle(1.0, 3.0);
  p.motion[0] = ParticleMotion::frozen;
  step(p, {0, 0, -9.81}, 1e-3, 0.0);
  EXPECT_EQ(p.z[0], 1.0);
  EXPECT_EQ(p.vz[0], 3.0);
}

TEST(VelocityVerlet, FindsTheFirstNonFiniteParticle) {
  auto p = one_particle(1.0, 0.0);
  ParticleSeed other;
  other.radius = 1e-3;
  p.add(other, 2500.0);
  EXPECT_EQ(dem::first_non_finite(p), 2u);
  p.vx[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(dem::first_non_finite(p), 1u);
}

}  // namespace
}  // namespace quicksand
