#include "quicksand/fluid/fluid_audit.hpp"

#include <numbers>

namespace quicksand {

FluidAudit audit_fluid(const SimulationState& state) {
  FluidAudit a;
  const FluidGrid& g = state.fluid;
  const ParticleArrays& p = state.particles;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!in_fluid_domain(g, p, i)) continue;
    const double volume = 4.0 / 3.0 * std::numbers::pi * p.radius[i] * p.radius[i] * p.radius[i];
    const double buoyancy[3] = {-g.fluid.density * volume * state.gravity[0], -g.fluid.density * volume * state.gravity[1],
                                -g.fluid.density * volume * state.gravity[2]};
    a.particle_force[0] += p.fluid_fx[i] - buoyancy[0];
    a.particle_force[1] += p.fluid_fy[i] - buoyancy[1];
    a.particle_force[2] += p.fluid_fz[i] - buoyancy[2];
    a.buoyancy += buoyancy[2];
    a.particle_volume += volume;
  }
  for (const auto& plate : state.plates) a.plate_force += plate.fluid_force[2];
  a.expected_particle_force = (g.base_pressure - g.top_pressure) * g.area();
  a.base_force = g.base_pressure * g.area();
  for (const double v : g.solid_volume) a.deposited_volume += v;
  if (g.carries_velocity) {
    a.drag_on_particles = g.drag_on_particles[2];
    if (!g.one_way)  // one-way: the fluid loses nothing
      for (std::size_t c = 0; c < g.count(); ++c) a.drag_lost_by_fluid += g.drag_sum[c] * g.fluid_vz[c] - g.drag_vz[c];
  }
  return a;
}

}  // namespace quicksand
