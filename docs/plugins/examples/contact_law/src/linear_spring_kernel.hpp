#pragma once
#include <cmath>
#include <numbers>

// The physics of the example contact law as stateless functions, SI units.
namespace example_contact {

/// Normal force magnitude of one contact, N (>= 0: never attractive, docs/conventions.md):
/// F_n = max(0, k delta + eta v_n) for an overlap `delta` [m] > 0, an approach speed `v_n` [m/s]
/// (> 0 closing), a stiffness `k` [N/m] and a dashpot `eta` [kg/s]. Cundall & Strack (1979)
/// Geotechnique 29:47.
inline double normal_force(double delta, double v_n, double k, double eta) {
  const double f = k * delta + eta * v_n;
  return f > 0.0 ? f : 0.0;
}

/// Dashpot coefficient eta = 2 zeta sqrt(m* k), kg/s, of a contact of effective mass `m_eff` [kg].
inline double dashpot(double zeta, double m_eff, double k) {
  return 2.0 * zeta * std::sqrt(m_eff * k);
}

/// Duration of a contact that is not clipped, s: t_c = pi / (omega_0 sqrt(1 - zeta^2)),
/// omega_0 = sqrt(k / m*) (a half period of the damped oscillator).
inline double contact_time(double m_eff, double k, double zeta) {
  return std::numbers::pi / (std::sqrt(k / m_eff) * std::sqrt(1.0 - zeta * zeta));
}

}  // namespace example_contact
