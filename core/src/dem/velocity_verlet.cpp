#include "quicksand/dem/velocity_verlet.hpp"

#include <cmath>

namespace quicksand::dem {

void half_kick(ParticleArrays& p, const std::array<double, 3>& gravity, double dt) {
  const double h = 0.5 * dt;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (p.motion[i] != ParticleMotion::free) continue;
    const double inv_m = 1.0 / p.mass[i];
    p.vx[i] += h * (p.fx[i] * inv_m + gravity[0]);
    p.vy[i] += h * (p.fy[i] * inv_m + gravity[1]);
    p.vz[i] += h * (p.fz[i] * inv_m + gravity[2]);
    const double inv_i = 1.0 / p.inertia[i];
    p.wx[i] += h * p.tx[i] * inv_i;
    p.wy[i] += h * p.ty[i] * inv_i;
    p.wz[i] += h * p.tz[i] * inv_i;
  }
}

void drift(ParticleArrays& p, double dt) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (p.motion[i] != ParticleMotion::free) continue;
    p.x[i] += dt * p.vx[i];
    p.y[i] += dt * p.vy[i];
    p.z[i] += dt * p.vz[i];
    p.rx[i] += dt * p.wx[i];
    p.ry[i] += dt * p.wy[i];
    p.rz[i] += dt * p.wz[i];
    p.turned[i] += dt * std::sqrt(p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
  }
}

void move_walls(std::vector<Wall>& walls, double dt) {
  for (auto& w : walls)
    for (int k = 0; k < 3; ++k) w.point[k] += dt * w.velocity[k];
}

std::size_t first_non_finite(const ParticleArrays& p) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double sum = p.x[i] + p.y[i] + p.z[i] + p.vx[i] + p.vy[i] + p.vz[i];
    if (!std::isfinite(sum)) return i;
  }
  return n;
}

}  // namespace quicksand::dem
