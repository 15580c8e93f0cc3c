#pragma once
#include <array>
#include <vector>

#include "quicksand/state/particle_arrays.hpp"
#include "quicksand/state/rigid_plate.hpp"

namespace quicksand::dem {

/// Sums the forces of each plate's members into its contact_force (N); members' forces are
/// the contact forces of the substep (ghosts already folded back).
void gather_plate_forces(const ParticleArrays& p, std::vector<RigidPlate>& plates);

/// Velocity-Verlet half kick of the plates: free axes gain (F_contact + F_external + M g) dt/2M,
/// prescribed axes take their prescribed velocity.
void plate_half_kick(std::vector<RigidPlate>& plates, const std::array<double, 3>& gravity, double dt);

/// Drift of the plates and their members by the plate velocity (members also take it as their
/// own velocity, with no spin, so that contacts see the plate's motion).
void plate_drift(ParticleArrays& p, std::vector<RigidPlate>& plates, double dt);

}  // namespace quicksand::dem
