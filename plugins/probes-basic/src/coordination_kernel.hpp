#pragma once
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace quicksand::probes {

/// Coordination numbers of a contact graph on `particles` vertices.
struct Coordination {
  std::size_t contacts = 0;   ///< N_c
  double z = 0;               ///< 2 N_c / N_p
  double z_mechanical = 0;    ///< without rattlers
  std::size_t rattlers = 0;   ///< particles removed (iterative) or N_0 + N_1 (Thornton)
};

/// Z and Z_m after removing, repeatedly, every particle with fewer than `min_contacts` contacts
/// (and its contacts). Edges are pairs of vertex indices, each contact once.
Coordination coordination_iterative(std::size_t particles, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges,
                                    std::size_t min_contacts);

/// Z and Thornton's (2000) Z_m = (2 N_c - N_1) / (N_p - N_0 - N_1), N_k = particles with k contacts.
Coordination coordination_thornton(std::size_t particles, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges);

}  // namespace quicksand::probes
