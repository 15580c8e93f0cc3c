#pragma once
#include <array>
#include <cstddef>

#include <vector>

#include "quicksand/state/domain.hpp"
#include "quicksand/state/particle_arrays.hpp"

namespace quicksand::dem {

/// Velocity Verlet (kick-drift-kick), the symplectic, time-reversible scheme of LAMMPS and
/// LIGGGHTS: second-order, exact for constant acceleration, bounded energy error for contacts.
/// Only free particles move; frozen and rigid-body members are left to their owners.

/// Half kick: v += (F/m + g) dt/2 and w += (T/I) dt/2 for every free particle.
void half_kick(ParticleArrays& p, const std::array<double, 3>& gravity, double dt);

/// Drift: x += v dt for every free particle, and the accumulated rotation r += w dt,
/// turned += |w| dt.
void drift(ParticleArrays& p, double dt);

/// Moves each wall by its velocity times dt.
void move_walls(std::vector<Wall>& walls, double dt);

/// Adds each local particle's stored fluid force (fluid_f*, N) to its force.
void add_fluid_forces(ParticleArrays& p);

/// Index of the first particle with a non-finite position or velocity, or p.size() when none.
std::size_t first_non_finite(const ParticleArrays& p);

}  // namespace quicksand::dem
