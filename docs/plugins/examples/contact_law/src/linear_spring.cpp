#include "linear_spring.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "linear_spring_kernel.hpp"

namespace example_contact {

LinearSpring::LinearSpring(quicksand::Parameters& params)
    : k_(params.number("stiffness")),
      zeta_(params.number("damping_ratio")),
      steps_per_collision_(params.number("steps_per_collision")) {}

double LinearSpring::undamped_contact_time(const quicksand::SimulationState& state) const {
  const auto& m = state.particles.mass;
  if (state.particles.size() == 0) return std::numeric_limits<double>::infinity();
  const double lightest = *std::min_element(m.begin(), m.begin() + state.particles.size());
  return contact_time(0.5 * lightest, k_, 0.0);
}

double LinearSpring::default_time_step(const quicksand::SimulationState& state) const {
  return undamped_contact_time(state) / steps_per_collision_;
}

double LinearSpring::max_stable_time_step(const quicksand::SimulationState& state) const {
  return undamped_contact_time(state) / 5.0;
}

void LinearSpring::add_forces(quicksand::ContactView& view) {
  auto& p = view.particles;
  // The dashpots act on the end-of-step velocity estimate when the loop provides one.
  const auto* e = view.dashpot_velocity;
  const auto& vx = e ? e->vx : p.vx;
  const auto& vy = e ? e->vy : p.vy;
  const auto& vz = e ? e->vz : p.vz;
  auto& pairs = view.pairs;
  for (std::size_t c = 0; c < pairs.size(); ++c) {
    const std::uint32_t i = pairs.i[c], j = pairs.j[c];
    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double delta = p.radius[i] + p.radius[j] - dist;
    double f = 0.0;
    if (delta > 0.0 && dist > 0.0) {
      const double nx = dx / dist, ny = dy / dist, nz = dz / dist;  // from i to j
      const double v_n = (vx[i] - vx[j]) * nx + (vy[i] - vy[j]) * ny + (vz[i] - vz[j]) * nz;
      const double m_eff = p.mass[i] * p.mass[j] / (p.mass[i] + p.mass[j]);
      f = normal_force(delta, v_n, k_, dashpot(zeta_, m_eff, k_));
      p.fx[i] -= f * nx, p.fy[i] -= f * ny, p.fz[i] -= f * nz;
      p.fx[j] += f * nx, p.fy[j] += f * ny, p.fz[j] += f * nz;
    }
    pairs.normal_force[c] = f;
    pairs.tangential_force[c] = 0.0;
    pairs.sliding[c] = 0;
    std::fill_n(pairs.tangential_vector.begin() + 3 * c, 3, 0.0);
  }
  auto& walls = view.wall_pairs;
  for (std::size_t c = 0; c < walls.size(); ++c) {
    const std::uint32_t i = walls.particle[c];
    const auto& w = view.domain.walls[walls.wall[c]];
    const double gap = (p.x[i] - w.point[0]) * w.normal[0] + (p.y[i] - w.point[1]) * w.normal[1] +
                       (p.z[i] - w.point[2]) * w.normal[2];
    const double delta = p.radius[i] - gap;
    double f = 0.0;
    if (delta > 0.0) {
      const double v_n =
          -((vx[i] - w.velocity[0]) * w.normal[0] + (vy[i] - w.velocity[1]) * w.normal[1] +
            (vz[i] - w.velocity[2]) * w.normal[2]);
      f = normal_force(delta, v_n, k_, dashpot(zeta_, p.mass[i], k_));
      p.fx[i] += f * w.normal[0], p.fy[i] += f * w.normal[1], p.fz[i] += f * w.normal[2];
    }
    walls.normal_force[c] = f;
    walls.tangential_force[c] = 0.0;
    walls.sliding[c] = 0;
    std::fill_n(walls.tangential_vector.begin() + 3 * c, 3, 0.0);
  }
}

}  // namespace example_contact
