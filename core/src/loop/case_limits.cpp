#include "quicksand/loop/case_limits.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "quicksand/errors.hpp"

namespace quicksand {

double machine_memory() {
  std::ifstream in("/proc/meminfo");
  std::string key, unit;
  double value = 0;
  while (in >> key >> value >> unit)
    if (key == "MemTotal:") return value * 1024.0;  // kB
  return std::numeric_limits<double>::infinity();
}

void check_particle_memory(double before, double count, double available, const std::string& pointer) {
  const double need = (before + count) * bytes_per_particle;
  if (need <= available) return;
  throw ParameterError({pointer,
                        fmt::format("{:.4g} particles would need about {:.3g} GB of memory, more than this machine's {:.3g} GB",
                                    before + count, need / 1e9, available / 1e9),
                        {fmt::format("{:.4g} particles from this source, {:.4g} before it; about {:.0f} bytes per particle",
                                     count, before, bytes_per_particle),
                         "insert fewer particles (the machine's memory is MemTotal of /proc/meminfo)"}});
}

void check_inside_domain(const ParticleArrays& p, std::size_t first, std::size_t last, const Domain& domain,
                         const std::string& pointer) {
  const Box& box = domain.box;
  for (std::size_t i = first; i < last; ++i) {
    const double c[3] = {p.x[i], p.y[i], p.z[i]};
    for (int k = 0; k < 3; ++k) {
      // A centre on the upper face is the lower face's image: allowed, as the first build wraps it.
      const double slack = 1e-12 * box.length(k);
      if (!box.periodic[k] || (c[k] >= box.lower[k] - slack && c[k] <= box.upper[k] + slack)) continue;
      throw ParameterError(
          {pointer,
           fmt::format("particle {} (tag {}) lies outside the box along {}: its centre at {:.6g} m, the box from {:.6g} to {:.6g} m",
                       i - first, p.tag[i], "xyz"[k], c[k], box.lower[k], box.upper[k]),
           {"the axis is periodic: every centre must lie in [/domain/lower, /domain/upper]",
            "move the particles or enlarge /domain"}});
    }
    for (std::size_t w = 0; w < domain.walls.size(); ++w) {
      const Wall& wall = domain.walls[w];
      double d = 0;
      for (int k = 0; k < 3; ++k) d += (c[k] - wall.point[k]) * wall.normal[k];
      if (d >= 0) continue;
      throw ParameterError(
          {pointer,
           fmt::format("particle {} (tag {}) lies behind /walls/{}: its centre ({:.6g}, {:.6g}, {:.6g}) m is {:.6g} m behind the plane",
                       i - first, p.tag[i], w, c[0], c[1], c[2], -d),
           {"a wall pushes a particle behind it back at once, with an enormous force",
            "move the particles to the side the wall's normal points to"}});
    }
  }
}

FastestTravel fastest_travel(const ParticleArrays& p, double dt) {
  FastestTravel fastest;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double speed = std::sqrt(p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
    if (!(speed * dt / p.radius[i] > fastest.fraction)) continue;
    fastest = {speed * dt / p.radius[i], speed, p.tag[i]};
  }
  return fastest;
}

DeepestOverlap deepest_overlap(const ParticleArrays& p, const dem::PairList& pairs, const dem::WallPairList& walls,
                               const std::vector<Wall>& wall_planes) {
  DeepestOverlap deepest;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t i = pairs.i[k], j = pairs.j[k];
    const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
    const double sum = p.radius[i] + p.radius[j];
    const double overlap = sum - std::sqrt(dx * dx + dy * dy + dz * dz);
    if (!(overlap / sum > deepest.fraction)) continue;
    const std::uint32_t owner_j = j < p.size() ? j : p.owner[j - p.size()];
    deepest = {overlap / sum, overlap, p.tag[i], static_cast<std::int64_t>(p.tag[owner_j]), 0};
  }
  for (std::size_t k = 0; k < walls.size(); ++k) {
    const std::uint32_t i = walls.particle[k];
    const Wall& wall = wall_planes[walls.wall[k]];
    const double d = (p.x[i] - wall.point[0]) * wall.normal[0] + (p.y[i] - wall.point[1]) * wall.normal[1] +
                     (p.z[i] - wall.point[2]) * wall.normal[2];
    const double overlap = p.radius[i] - d;
    if (!(overlap / p.radius[i] > deepest.fraction)) continue;
    deepest = {overlap / p.radius[i], overlap, p.tag[i], -1, walls.wall[k]};
  }
  return deepest;
}

}  // namespace quicksand
