#include "quicksand/dem/rigid_plates.hpp"

#include "quicksand/parallel/threads.hpp"

namespace quicksand::dem {

void gather_plate_forces(const ParticleArrays& p, std::vector<RigidPlate>& plates) {
  for (auto& plate : plates) plate.contact_force = {0, 0, 0};
  if (plates.empty()) return;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] < 0) continue;
    auto& f = plates[static_cast<std::size_t>(p.body[i])].contact_force;
    f[0] += p.fx[i];
    f[1] += p.fy[i];
    f[2] += p.fz[i];
  }
}

void plate_half_kick(std::vector<RigidPlate>& plates, const std::array<double, 3>& gravity, double dt) {
  for (auto& plate : plates)
    for (int k = 0; k < 3; ++k) {
      if (plate.axis[k] != PlateAxis::free) continue;
      const double force = plate.contact_force[k] + plate.fluid_force[k] + plate.external_force[k] + (plate.gravity ? plate.mass * gravity[k] : 0.0);
      plate.velocity[k] += 0.5 * dt * force / plate.mass;
    }
}

void plate_drift(ParticleArrays& p, std::vector<RigidPlate>& plates, double dt) {
  if (plates.empty()) return;
  for (auto& plate : plates)
    for (int k = 0; k < 3; ++k) plate.displacement[k] += dt * plate.velocity[k];
  const std::size_t n = p.size();
#pragma omp parallel for schedule(static) if (n >= parallel::threshold())  // each member on its own
  for (std::size_t i = 0; i < n; ++i) {
    if (p.body[i] < 0) continue;
    const auto& v = plates[static_cast<std::size_t>(p.body[i])].velocity;
    p.vx[i] = v[0], p.vy[i] = v[1], p.vz[i] = v[2];
    p.wx[i] = p.wy[i] = p.wz[i] = 0.0;
    p.x[i] += dt * v[0];
    p.y[i] += dt * v[1];
    p.z[i] += dt * v[2];
  }
}

}  // namespace quicksand::dem
