#pragma once
#include <cstddef>

#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// Whether particle i takes part in the fluid coupling: a particle that is not a plate member
/// (plates are outside the fluid domain, docs/conventions.md) whose centre lies in the fluid
/// domain. Frozen particles take part (a rigid packing); the integrator ignores their forces.
inline bool in_fluid_domain(const FluidGrid& g, const ParticleArrays& p, std::size_t i) {
  return p.body[i] < 0 && p.z[i] >= g.z_bottom && p.z[i] <= g.z_top;
}

/// The momentum and volume balance a coupled run must satisfy (docs/conventions.md), SI. With a
/// Darcy solver the particles receive (p_base - p_top) A; with a fluid velocity the drag they
/// receive is what the fluid loses.
struct FluidAudit {
  double particle_force[3] = {0, 0, 0};  ///< fluid force on the particles in the domain without buoyancy, N
  double expected_particle_force = 0;    ///< (p_base - p_top) A, N (upward)
  double plate_force = 0;                ///< z fluid force on the plates, N (p_top A when undrained)
  double base_force = 0;                 ///< p_base A, N: what the whole solid receives
  double buoyancy = 0;                   ///< z buoyancy on those particles, rho_f g V, N
  double deposited_volume = 0;           ///< solid volume on the grid, m^3
  double particle_volume = 0;            ///< volume of the particles in the fluid domain, m^3
  double drag_on_particles = 0;          ///< z drag the particles received, N (with a fluid velocity)
  double drag_lost_by_fluid = 0;         ///< z momentum the fluid lost to them, sum (sum w f) u - sum w f v, N (0 one-way)
};

/// The audit of `state` now (its fluid forces as last computed).
FluidAudit audit_fluid(const SimulationState& state);

}  // namespace quicksand
