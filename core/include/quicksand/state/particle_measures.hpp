#pragma once
#include <array>
#include <cstddef>

#include "quicksand/state/domain.hpp"
#include "quicksand/state/particle_arrays.hpp"

namespace quicksand {

/// Kinetic energy of the free local particles, J.
struct KineticEnergy {
  double translational = 0;  ///< sum 1/2 m v.v
  double rotational = 0;     ///< sum 1/2 I w.w
  std::size_t particles = 0; ///< free particles counted
};

/// Sums the kinetic energy of the free local particles of `p`.
KineticEnergy kinetic_energy(const ParticleArrays& p);

/// Whether the centre of particle `i` lies in the box [lower, upper] (m, bounds included).
inline bool centre_inside(const ParticleArrays& p, std::size_t i, const std::array<double, 3>& lower,
                          const std::array<double, 3>& upper) {
  return p.x[i] >= lower[0] && p.x[i] <= upper[0] && p.y[i] >= lower[1] && p.y[i] <= upper[1] && p.z[i] >= lower[2] &&
         p.z[i] <= upper[2];
}

/// Whether the centre of particle `i`, first wrapped into `box` along its periodic axes, lies in
/// [lower, upper] (m, bounds included). Between neighbour-list builds a particle may sit just past
/// a periodic face (positions are wrapped only at a build); its image inside the box is the one
/// a region of the box means.
bool centre_inside(const ParticleArrays& p, std::size_t i, const Box& box, const std::array<double, 3>& lower,
                   const std::array<double, 3>& upper);

}  // namespace quicksand
