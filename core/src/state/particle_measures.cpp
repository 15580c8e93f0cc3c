#include "quicksand/state/particle_measures.hpp"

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

}  // namespace quicksand
