#include "quicksand/state/particle_arrays.hpp"

#include <algorithm>
#include <numbers>

namespace quicksand {

namespace {
template <class... V>
void reserve_all(std::size_t n, V&... vectors) {
  (vectors.reserve(n), ...);
}
}  // namespace

void ParticleArrays::reserve(std::size_t n) {
  reserve_all(n, x, y, z, vx, vy, vz, wx, wy, wz, fx, fy, fz, tx, ty, tz, radius, mass, inertia,
              material, motion);
}

void ParticleArrays::add(const ParticleSeed& seed, double density) {
  const double r = seed.radius;
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  x.push_back(seed.position[0]);
  y.push_back(seed.position[1]);
  z.push_back(seed.position[2]);
  vx.push_back(seed.velocity[0]);
  vy.push_back(seed.velocity[1]);
  vz.push_back(seed.velocity[2]);
  for (auto* v : {&wx, &wy, &wz, &fx, &fy, &fz, &tx, &ty, &tz}) v->push_back(0.0);
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.4 * m * r * r);  // solid sphere: I = 2/5 m r^2
  material.push_back(seed.material);
  motion.push_back(ParticleMotion::free);
}

void ParticleArrays::clear_forces() {
  for (auto* v : {&fx, &fy, &fz, &tx, &ty, &tz}) std::fill(v->begin(), v->end(), 0.0);
}

}  // namespace quicksand
