#include "quicksand/dem/contact_graph.hpp"

namespace quicksand::dem {

std::vector<std::pair<std::uint32_t, std::uint32_t>> touching_contacts(const SimulationState& state) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  if (!state.pairs) return edges;
  const auto& p = state.particles;
  const auto& pairs = *state.pairs;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t i = pairs.i[k], j = pairs.j[k];
    if (!spheres_touch(p, i, j)) continue;
    const std::uint32_t owner = j < p.size() ? j : p.owner[j - p.size()];
    if (p.motion[i] != ParticleMotion::free || p.motion[owner] != ParticleMotion::free) continue;
    edges.emplace_back(i, owner);
  }
  return edges;
}

}  // namespace quicksand::dem
