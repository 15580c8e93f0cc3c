#pragma once
#include <cmath>

namespace quicksand::contact {

/// One contact as the kernels see it, SI units. `normal` points from particle i to j (or from
/// the particle into the wall); `velocity` is the velocity of i's contact point relative to j's
/// over the step (the half-step velocity: velocity x dt is the step's displacement, which the
/// tangential spring takes); `dashpot_velocity` the same relative velocity as the dashpots see it
/// (the end-of-step estimate, or `velocity` again; see ContactView::dashpot_velocity).
struct ContactInput {
  double overlap;      ///< delta > 0, m
  double normal[3];    ///< unit vector, i -> j
  double velocity[3];  ///< relative contact-point velocity of i with respect to j over the step, m/s
  double r_eff;        ///< R* = R_i R_j / (R_i + R_j) (R_i against a wall), m
  double m_eff;        ///< m* = m_i m_j / (m_i + m_j) (m_i against a wall), kg
  double dt;           ///< DEM substep, s
  double dashpot_velocity[3];  ///< relative contact-point velocity the dashpots act on, m/s
};

/// Result on particle i (j receives the opposite): normal force magnitude (>= 0, repulsive,
/// acting along -normal on i) and the tangential force vector on i, N.
struct ContactOutput {
  double normal_force = 0;
  double tangential[3] = {0, 0, 0};
};

/// Projects the stored tangential spring onto the plane normal to `n`, keeping its length, then
/// adds the tangential relative displacement v_t dt (Mindlin incremental spring). Written with
/// selects instead of branches, so that a loop over contacts vectorises.
inline void advance_spring(double* spring, const double* n, const double* v_t, double dt) {
  const double along = spring[0] * n[0] + spring[1] * n[1] + spring[2] * n[2];
  const double before2 = spring[0] * spring[0] + spring[1] * spring[1] + spring[2] * spring[2];
  const double after2 = before2 - along * along;  // |s - (s.n) n|^2, n a unit vector
  // Rotated into the tangent plane with |spring| kept (scale 1 exactly when s.n = 0).
  const double scale = after2 > 0 ? std::sqrt(before2 / (after2 > 0 ? after2 : 1.0)) : 1.0;
  for (int k = 0; k < 3; ++k) spring[k] = (spring[k] - along * n[k]) * scale + v_t[k] * dt;
}

/// Tangential force of a spring (stiffness kt, N/m) and dashpot (ct, kg/s) with a Coulomb cap
/// mu F_n applied to their sum; on sliding the spring is reset so that spring plus dashpot equals
/// the capped force (docs/conventions.md). The spring is discarded only when the dashpot alone
/// exceeds the cap (ct |v_t| > mu F_n, as in the first steps of a fast sliding contact): the reset
/// would then leave a spring pushing along the slip, which the next, stiffer step would turn into
/// friction along the sliding direction. Elastic recoil (the spring unloading while the contact
/// point reverses, in oblique impacts below the sliding transition) keeps its spring. `spring` is
/// the stored tangential displacement, m; `v_t` the tangential slip velocity, m/s; `out` the force
/// on i, N. Branch-free (selects), like advance_spring().
inline void coulomb_tangential(double* spring, const double* v_t, double kt, double ct, double mu,
                               double normal_force, double* out) {
  double magnitude2 = 0, dashpot2 = 0;
  for (int k = 0; k < 3; ++k) {
    out[k] = -kt * spring[k] - ct * v_t[k];
    magnitude2 += out[k] * out[k];
    dashpot2 += ct * ct * v_t[k] * v_t[k];
  }
  const double cap = mu * normal_force;
  const bool slip = magnitude2 > cap * cap;  // implies magnitude2 > 0
  const double scale = slip ? cap / std::sqrt(slip ? magnitude2 : 1.0) : 1.0;
  const double inv_kt = kt > 0 ? 1.0 / (kt > 0 ? kt : 1.0) : 0.0;
  const double keep = dashpot2 > cap * cap ? 0.0 : 1.0;  // the dashpot alone exceeds the cap
  for (int k = 0; k < 3; ++k) {
    out[k] *= scale;
    const double reset = -(out[k] + ct * v_t[k]) * inv_kt;
    spring[k] = slip ? keep * reset : spring[k];
  }
}

/// Splits `velocity` into its component along `normal` (positive when approaching) and the
/// tangential part `v_t`.
inline double split_velocity(const double* velocity, const double* normal, double* v_t) {
  const double vn = velocity[0] * normal[0] + velocity[1] * normal[1] + velocity[2] * normal[2];
  for (int k = 0; k < 3; ++k) v_t[k] = velocity[k] - vn * normal[k];
  return vn;
}

}  // namespace quicksand::contact
