#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "quicksand/state/simulation_state.hpp"

namespace quicksand::dem {

/// Whether particles i and j (j may be a ghost) of `p` touch: centre distance < r_i + r_j.
inline bool spheres_touch(const ParticleArrays& p, std::uint32_t i, std::uint32_t j) {
  const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
  const double reach = p.radius[i] + p.radius[j];
  return dx * dx + dy * dy + dz * dz < reach * reach;
}

/// The touching particle-particle contacts (centre distance < r_i + r_j) between free local
/// particles, as pairs of local indices (a ghost is replaced by its owner).
std::vector<std::pair<std::uint32_t, std::uint32_t>> touching_contacts(const SimulationState& state);

}  // namespace quicksand::dem
