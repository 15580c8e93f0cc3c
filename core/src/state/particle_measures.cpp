#include "quicksand/state/particle_measures.hpp"

#include <cmath>

namespace quicksand {

KineticEnergy kinetic_energy(const ParticleArrays& p) {
  KineticEnergy e;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.motion[i] != ParticleMotion::free) continue;
    ++e.particles;
    e.translational += 0.5 * p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
    e.rotational += 0.5 * p.inertia[i] * (p.wx[i] * p.wx[i] + p.wy[i] * p.wy[i] + p.wz[i] * p.wz[i]);
  }
  return e;
}

bool centre_inside(const ParticleArrays& p, std::size_t i, const Box& box, const std::array<double, 3>& lower,
                   const std::array<double, 3>& upper) {
  const std::array<double, 3> at = {p.x[i], p.y[i], p.z[i]};
  for (std::size_t k = 0; k < 3; ++k) {
    double x = at[k];
    const double length = box.length(static_cast<int>(k));
    if (box.periodic[k]) x -= length * std::floor((x - box.lower[k]) / length);
    if (!(x >= lower[k] && x <= upper[k])) return false;
  }
  return true;
}

}  // namespace quicksand
