#include "quicksand/dem/velocity_verlet.hpp"

#include <cmath>

#include "quicksand/parallel/threads.hpp"

namespace quicksand::dem {

// The loops read and write through restrict-qualified pointers and weigh each update by
// `free` (1 or 0) instead of branching, so that the compiler vectorises them. Each particle is
// updated on its own, so the loops are split among the threads (static chunks) with no effect
// on the result.

void half_kick(ParticleArrays& p, const std::array<double, 3>& gravity, double dt) {
  const double h = 0.5 * dt, gx = gravity[0], gy = gravity[1], gz = gravity[2];
  const std::size_t n = p.size();
  double* __restrict vx = p.vx.data();
  double* __restrict vy = p.vy.data();
  double* __restrict vz = p.vz.data();
  double* __restrict wx = p.wx.data();
  double* __restrict wy = p.wy.data();
  double* __restrict wz = p.wz.data();
  const double* __restrict fx = p.fx.data();
  const double* __restrict fy = p.fy.data();
  const double* __restrict fz = p.fz.data();
  const double* __restrict tx = p.tx.data();
  const double* __restrict ty = p.ty.data();
  const double* __restrict tz = p.tz.data();
  const double* __restrict mass = p.mass.data();
  const double* __restrict inertia = p.inertia.data();
  const ParticleMotion* __restrict motion = p.motion.data();
#pragma omp parallel for schedule(static) if (n >= parallel::threshold())
  for (std::size_t i = 0; i < n; ++i) {
    const double weight = motion[i] == ParticleMotion::free ? h : 0.0;
    const double inv_m = 1.0 / mass[i], inv_i = 1.0 / inertia[i];
    vx[i] += weight * (fx[i] * inv_m + gx);
    vy[i] += weight * (fy[i] * inv_m + gy);
    vz[i] += weight * (fz[i] * inv_m + gz);
    wx[i] += weight * tx[i] * inv_i;
    wy[i] += weight * ty[i] * inv_i;
    wz[i] += weight * tz[i] * inv_i;
  }
}

void drift(ParticleArrays& p, double dt) {
  const std::size_t n = p.size();
  double* __restrict x = p.x.data();
  double* __restrict y = p.y.data();
  double* __restrict z = p.z.data();
  double* __restrict rx = p.rx.data();
  double* __restrict ry = p.ry.data();
  double* __restrict rz = p.rz.data();
  double* __restrict turned = p.turned.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict vz = p.vz.data();
  const double* __restrict wx = p.wx.data();
  const double* __restrict wy = p.wy.data();
  const double* __restrict wz = p.wz.data();
  const ParticleMotion* __restrict motion = p.motion.data();
#pragma omp parallel for schedule(static) if (n >= parallel::threshold())
  for (std::size_t i = 0; i < n; ++i) {
    const double step = motion[i] == ParticleMotion::free ? dt : 0.0;
    x[i] += step * vx[i];
    y[i] += step * vy[i];
    z[i] += step * vz[i];
    rx[i] += step * wx[i];
    ry[i] += step * wy[i];
    rz[i] += step * wz[i];
    turned[i] += step * std::sqrt(wx[i] * wx[i] + wy[i] * wy[i] + wz[i] * wz[i]);
  }
}

void move_walls(std::vector<Wall>& walls, double dt) {
  for (auto& w : walls)
    for (int k = 0; k < 3; ++k) w.point[k] += dt * w.velocity[k];
}

void add_fluid_forces(ParticleArrays& p) {
  const std::size_t n = p.size();
  double* __restrict fx = p.fx.data();
  double* __restrict fy = p.fy.data();
  double* __restrict fz = p.fz.data();
  const double* __restrict gx = p.fluid_fx.data();
  const double* __restrict gy = p.fluid_fy.data();
  const double* __restrict gz = p.fluid_fz.data();
#pragma omp parallel for schedule(static) if (n >= parallel::threshold())
  for (std::size_t i = 0; i < n; ++i) fx[i] += gx[i], fy[i] += gy[i], fz[i] += gz[i];
}

std::size_t first_non_finite(const ParticleArrays& p) {
  const std::size_t n = p.size();
  std::size_t first = n;  // the smallest such index whatever the threads: a min reduction
#pragma omp parallel for schedule(static) reduction(min : first) if (n >= parallel::threshold())
  for (std::size_t i = 0; i < n; ++i) {
    const double sum = p.x[i] + p.y[i] + p.z[i] + p.vx[i] + p.vy[i] + p.vz[i];
    if (!std::isfinite(sum) && i < first) first = i;
  }
  return first;
}

}  // namespace quicksand::dem
