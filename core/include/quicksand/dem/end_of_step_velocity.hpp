#pragma once
#include <array>
#include <vector>

#include "quicksand/state/particle_arrays.hpp"

namespace quicksand::dem {

/// Velocities (m/s) and angular velocities (rad/s) of every particle, locals and ghosts, at the
/// end of the current DEM substep as estimated before its forces are known: the dashpots of a
/// contact law read them instead of the half-step velocity, which makes a damped contact second
/// order in dt (docs/architecture.md, "Dashpot velocity").
struct EndOfStepVelocity {
  std::vector<double> vx, vy, vz, wx, wy, wz;
};

/// Fills `out` with v + (F/m + g) dt/2 and w + (T/I) dt/2 for free particles, from the half-step
/// velocities and the previous substep's forces F, T (contact plus fluid) still in `p`; the
/// velocity unchanged for frozen particles and plate members; ghosts copy their owners. Call it
/// after the drift and the neighbour update, before the forces are cleared. The estimate differs
/// from the true end-of-step velocity by (dt/2)(a(t + dt) - a(t)) = O(dt^2).
void estimate_end_of_step_velocity(const ParticleArrays& p, const std::array<double, 3>& gravity, double dt,
                                   EndOfStepVelocity& out);

}  // namespace quicksand::dem
