#pragma once
#include <cmath>
#include <cstddef>
#include <vector>

#include "contact_kernel.hpp"
#include "quicksand/interfaces/contact_model.hpp"

namespace quicksand::contact {

/// Per-material-pair coefficients of type C, symmetric, indexed by the two material indices.
template <class C>
class PairTable {
 public:
  void resize(std::size_t materials) {
    n_ = materials;
    table_.assign(n_ * n_, C{});
  }
  C& at(std::size_t a, std::size_t b) { return table_[a * n_ + b]; }
  const C& at(std::size_t a, std::size_t b) const { return table_[a * n_ + b]; }

 private:
  std::size_t n_ = 0;
  std::vector<C> table_;
};

/// Which rolling-resistance torque a model adds.
enum class Rolling { none, constant_torque };

/// Constant directional rolling torque on i: -mu_r R* F_n w_r/|w_r|, with w_r the relative
/// angular velocity w_i - w_j without its component along n (Ai et al. 2011, model A).
inline void rolling_torque(const double* w_rel, const double* n, double mu_r, double r_eff, double normal_force,
                           double* torque) {
  const double along = w_rel[0] * n[0] + w_rel[1] * n[1] + w_rel[2] * n[2];
  double w[3], m2 = 0;
  for (int k = 0; k < 3; ++k) {
    w[k] = w_rel[k] - along * n[k];
    m2 += w[k] * w[k];
  }
  if (m2 <= 0) return;
  const double scale = -mu_r * r_eff * normal_force / std::sqrt(m2);
  for (int k = 0; k < 3; ++k) torque[k] += scale * w[k];
}

inline void cross(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

/// Effective mass of a pair, a particle that is not free counting as infinitely heavy.
inline double effective_mass(const ParticleArrays& p, std::size_t i, std::size_t j) {
  const bool fi = p.motion[i] == ParticleMotion::free, fj = p.motion[j] == ParticleMotion::free;
  if (fi && fj) return p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
  return fi ? p.mass[i] : p.mass[j];
}

/// Runs `kernel(input, coefficients, history) -> ContactOutput` over every touching pair and
/// particle-wall contact of `view`, applying forces and torques (tangential and rolling).
/// History of pairs that do not touch is reset to zero. `C` must have a `rolling_friction` member.
template <class C, class Kernel>
void add_contact_forces(ContactView& view, const PairTable<C>& table, Rolling rolling, Kernel&& kernel) {
  auto& p = view.particles;
  auto& pairs = view.pairs;
  const std::size_t h = pairs.stride;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::size_t i = pairs.i[k], j = pairs.j[k];
    double* history = pairs.history.data() + k * h;
    const double r[3] = {p.x[j] - p.x[i], p.y[j] - p.y[i], p.z[j] - p.z[i]};
    const double reach = p.radius[i] + p.radius[j];
    const double d2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    if (d2 >= reach * reach) {  // not touching: forget the history (writing only what is not zero)
      bool stale = pairs.normal_force[k] != 0.0 || pairs.tangential_force[k] != 0.0;
      for (std::size_t q = 0; q < h; ++q) stale = stale || history[q] != 0.0;
      if (stale) {
        for (std::size_t q = 0; q < h; ++q) history[q] = 0.0;
        pairs.normal_force[k] = pairs.tangential_force[k] = 0.0;
      }
      continue;
    }
    const double d = std::sqrt(d2);
    ContactInput in{reach - d, {r[0] / d, r[1] / d, r[2] / d}, {}, p.radius[i] * p.radius[j] / reach,
                    effective_mass(p, i, j), view.dt};
    const double ai = p.radius[i] - 0.5 * in.overlap, aj = p.radius[j] - 0.5 * in.overlap;
    const double w_sum[3] = {ai * p.wx[i] + aj * p.wx[j], ai * p.wy[i] + aj * p.wy[j], ai * p.wz[i] + aj * p.wz[j]};
    double spin[3];
    cross(w_sum, in.normal, spin);
    in.velocity[0] = p.vx[i] - p.vx[j] + spin[0];
    in.velocity[1] = p.vy[i] - p.vy[j] + spin[1];
    in.velocity[2] = p.vz[i] - p.vz[j] + spin[2];
    const C& c = table.at(p.material[i], p.material[j]);
    const ContactOutput out = kernel(in, c, history);
    pairs.normal_force[k] = out.normal_force;
    pairs.tangential_force[k] = std::sqrt(out.tangential[0] * out.tangential[0] + out.tangential[1] * out.tangential[1] +
                                          out.tangential[2] * out.tangential[2]);
    const double f[3] = {-out.normal_force * in.normal[0] + out.tangential[0],
                         -out.normal_force * in.normal[1] + out.tangential[1],
                         -out.normal_force * in.normal[2] + out.tangential[2]};
    double nt[3];
    cross(in.normal, out.tangential, nt);  // n x F_t: torque per unit lever arm, same on i and j
    double roll[3] = {0, 0, 0};
    if (rolling == Rolling::constant_torque) {
      const double w_rel[3] = {p.wx[i] - p.wx[j], p.wy[i] - p.wy[j], p.wz[i] - p.wz[j]};
      rolling_torque(w_rel, in.normal, c.rolling_friction, in.r_eff, out.normal_force, roll);
    }
    p.fx[i] += f[0], p.fy[i] += f[1], p.fz[i] += f[2];
    p.fx[j] -= f[0], p.fy[j] -= f[1], p.fz[j] -= f[2];
    p.tx[i] += ai * nt[0] + roll[0], p.ty[i] += ai * nt[1] + roll[1], p.tz[i] += ai * nt[2] + roll[2];
    p.tx[j] += aj * nt[0] - roll[0], p.ty[j] += aj * nt[1] - roll[1], p.tz[j] += aj * nt[2] - roll[2];
  }

  auto& walls = view.wall_pairs;
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const std::size_t i = walls.particle[k];
    const Wall& wall = view.domain.walls[walls.wall[k]];
    double* history = walls.history.data() + k * h;
    const double s = (p.x[i] - wall.point[0]) * wall.normal[0] + (p.y[i] - wall.point[1]) * wall.normal[1] +
                     (p.z[i] - wall.point[2]) * wall.normal[2];
    if (s >= p.radius[i]) {
      for (std::size_t q = 0; q < h; ++q) history[q] = 0.0;
      walls.normal_force[k] = walls.tangential_force[k] = 0.0;
      continue;
    }
    ContactInput in{p.radius[i] - s, {-wall.normal[0], -wall.normal[1], -wall.normal[2]}, {}, p.radius[i], p.mass[i],
                    view.dt};
    const double ai = s;  // the contact point lies on the wall plane
    const double w[3] = {ai * p.wx[i], ai * p.wy[i], ai * p.wz[i]};
    double spin[3];
    cross(w, in.normal, spin);
    for (int q = 0; q < 3; ++q) in.velocity[q] = (q == 0 ? p.vx[i] : q == 1 ? p.vy[i] : p.vz[i]) - wall.velocity[q] + spin[q];
    const C& c = table.at(p.material[i], wall.material);
    const ContactOutput out = kernel(in, c, history);
    walls.normal_force[k] = out.normal_force;
    walls.tangential_force[k] = std::sqrt(out.tangential[0] * out.tangential[0] + out.tangential[1] * out.tangential[1] +
                                          out.tangential[2] * out.tangential[2]);
    double nt[3];
    cross(in.normal, out.tangential, nt);
    double roll[3] = {0, 0, 0};
    if (rolling == Rolling::constant_torque) {
      const double w_rel[3] = {p.wx[i], p.wy[i], p.wz[i]};
      rolling_torque(w_rel, in.normal, c.rolling_friction, in.r_eff, out.normal_force, roll);
    }
    p.fx[i] += -out.normal_force * in.normal[0] + out.tangential[0];
    p.fy[i] += -out.normal_force * in.normal[1] + out.tangential[1];
    p.fz[i] += -out.normal_force * in.normal[2] + out.tangential[2];
    p.tx[i] += ai * nt[0] + roll[0], p.ty[i] += ai * nt[1] + roll[1], p.tz[i] += ai * nt[2] + roll[2];
  }
}

}  // namespace quicksand::contact
