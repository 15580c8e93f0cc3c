#include "coordination_kernel.hpp"

namespace quicksand::probes {

namespace {
std::vector<std::size_t> degrees(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges) {
  std::vector<std::size_t> d(n, 0);
  for (const auto& [a, b] : edges) ++d[a], ++d[b];
  return d;
}
}  // namespace

Coordination coordination_iterative(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges,
                                    std::size_t min_contacts) {
  Coordination c;
  c.contacts = edges.size();
  c.z = n ? 2.0 * static_cast<double>(edges.size()) / static_cast<double>(n) : 0.0;
  auto degree = degrees(n, edges);
  std::vector<std::vector<std::uint32_t>> neighbours(n);
  for (const auto& [a, b] : edges) neighbours[a].push_back(b), neighbours[b].push_back(a);
  enum : std::uint8_t { alive, queued, removed };
  std::vector<std::uint8_t> state(n, alive);
  std::vector<std::uint32_t> queue;
  for (std::uint32_t i = 0; i < n; ++i)
    if (degree[i] < min_contacts) state[i] = queued, queue.push_back(i);
  std::size_t remaining = edges.size();
  while (!queue.empty()) {
    const std::uint32_t i = queue.back();
    queue.pop_back();
    state[i] = removed;
    ++c.rattlers;
    for (std::uint32_t j : neighbours[i]) {
      if (state[j] == removed) continue;  // that contact went with j
      --remaining;
      if (--degree[j] < min_contacts && state[j] == alive) state[j] = queued, queue.push_back(j);
    }
  }
  const std::size_t kept = n - c.rattlers;
  c.z_mechanical = kept ? 2.0 * static_cast<double>(remaining) / static_cast<double>(kept) : 0.0;
  return c;
}

Coordination coordination_thornton(std::size_t n, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& edges) {
  Coordination c;
  c.contacts = edges.size();
  c.z = n ? 2.0 * static_cast<double>(edges.size()) / static_cast<double>(n) : 0.0;
  const auto degree = degrees(n, edges);
  std::size_t n0 = 0, n1 = 0;
  for (std::size_t d : degree) n0 += d == 0, n1 += d == 1;
  c.rattlers = n0 + n1;
  const double kept = static_cast<double>(n - n0 - n1);
  c.z_mechanical = kept > 0 ? (2.0 * static_cast<double>(edges.size()) - static_cast<double>(n1)) / kept : 0.0;
  return c;
}

}  // namespace quicksand::probes
