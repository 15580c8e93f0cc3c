#include "contact_gather.hpp"

#include <cmath>

namespace quicksand::probes {

GatheredContacts free_contacts(const SimulationState& state, double z_min, double z_max) {
  GatheredContacts g;
  if (!state.pairs) return g;
  const auto& p = state.particles;
  const auto& pairs = *state.pairs;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t i = pairs.i[k],
                        j = pairs.j[k];  // j may be a ghost: its position is the image's
    const std::array<double, 3> l = {p.x[j] - p.x[i], p.y[j] - p.y[i], p.z[j] - p.z[i]};
    const double d = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]),
                 reach = p.radius[i] + p.radius[j];
    if (d >= reach || d <= 0) continue;
    const std::uint32_t owner = j < p.size() ? j : p.owner[j - p.size()];
    if (p.motion[i] != ParticleMotion::free || p.motion[owner] != ParticleMotion::free) continue;
    ContactSample c;
    for (int q = 0; q < 3; ++q) {
      c.normal[q] = l[q] / d;
      c.branch[q] = l[q];
      c.tangential_force[q] = -pairs.tangential_vector[3 * k + q];  // stored: F_t on i
    }
    c.normal_force = pairs.normal_force[k];
    const double z_c = p.z[i] + (p.radius[i] - 0.5 * (reach - d)) * c.normal[2];
    if (z_c < z_min || z_c > z_max) continue;
    g.contacts.push_back(c);
    g.height.push_back(z_c);
  }
  return g;
}

}  // namespace quicksand::probes
