#include "random_spheres.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <unordered_map>

#include "quicksand/errors.hpp"

namespace quicksand::sources {

std::vector<double> truncated_gaussian_diameters(std::size_t count, double mean, double sd, double truncation,
                                                 std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(mean, sd);
  std::vector<double> out(count);
  for (auto& d : out) {
    do d = sd > 0 ? gauss(rng) : mean;
    while (std::abs(d - mean) > truncation * sd);
  }
  return out;
}

RandomSpheres::RandomSpheres(Parameters& params)
    : material_(params.string("material")),
      count_(static_cast<std::size_t>(params.integer("count"))),
      mean_(params.number("mean_diameter")),
      sd_(params.number("relative_sd") * mean_),
      truncation_(params.number("truncation")),
      spread_(params.number("velocity_spread")),
      seed_(static_cast<std::uint64_t>(params.integer("seed"))),
      attempts_(static_cast<std::size_t>(params.integer("attempts_per_sphere"))) {
  const auto lo = params.numbers("lower", 3), hi = params.numbers("upper", 3);
  for (int k = 0; k < 3; ++k) lower_[k] = lo[k], upper_[k] = hi[k];
  // Jensen: the mean sphere volume is at least pi/6 mean^3, so this fraction is a lower bound.
  double box = 1;
  for (int k = 0; k < 3; ++k) box *= std::max(0.0, upper_[k] - lower_[k]);
  const double fraction = static_cast<double>(count_) * std::numbers::pi / 6 * mean_ * mean_ * mean_ / box;
  if (!(fraction <= random_close_packing))
    throw ParameterError({"/count", fmt::format("{} spheres of mean diameter {} m fill at least {:.3g} of the box's volume", count_, mean_, fraction),
                          {fmt::format("allowed: at most {} (random close packing); random placement jams near 0.3",
                                       random_close_packing),
                           "enlarge the box (lower/upper) or place fewer spheres"}});
  if (truncation_ * sd_ >= mean_)
    throw ParameterError({"/truncation", "the truncated distribution reaches zero or negative diameters",
                          {"lower relative_sd or truncation so that mean - truncation sd > 0"}});
}

namespace {
// Accepted spheres binned in cells at least as wide as the largest diameter. Along a periodic
// axis the cells tile the period exactly and their indices wrap, so that neighbours across the
// boundary are found.
struct Grid {
  std::array<double, 3> cell{};
  std::array<std::int64_t, 3> wrap{};  // cells along a periodic axis, 0 for the others
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;

  Grid(const Box& box, double width) {
    for (int k = 0; k < 3; ++k) {
      cell[k] = width;
      if (!box.periodic[k]) continue;
      wrap[k] = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(box.length(k) / width)));
      cell[k] = box.length(k) / static_cast<double>(wrap[k]);
    }
  }
  std::int64_t index(double v, int k) const { return static_cast<std::int64_t>(std::floor(v / cell[k])); }
  std::int64_t key(std::array<std::int64_t, 3> c) const {
    for (int k = 0; k < 3; ++k)
      if (wrap[k]) c[k] = ((c[k] % wrap[k]) + wrap[k]) % wrap[k];
    return (c[0] * 73856093) ^ (c[1] * 19349663) ^ (c[2] * 83492791);
  }
};
}  // namespace

void RandomSpheres::insert(SimulationState& state) {
  auto diameters = truncated_gaussian_diameters(count_, mean_, sd_, truncation_, seed_);
  std::sort(diameters.begin(), diameters.end(), std::greater<>());  // largest first: fewer rejections
  const std::int32_t material = state.materials.index_of(material_).value();
  const auto& box = state.domain.box;
  std::mt19937_64 rng(seed_ + 1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Grid grid(box, diameters.front());
  std::vector<std::array<double, 4>> placed;  // x, y, z, r
  placed.reserve(count_);
  auto overlaps = [&](const std::array<double, 3>& c, double r) {
    std::int64_t base[3];
    for (int k = 0; k < 3; ++k) base[k] = grid.index(c[k], k);
    for (std::int64_t di = -1; di <= 1; ++di)
      for (std::int64_t dj = -1; dj <= 1; ++dj)
        for (std::int64_t dk = -1; dk <= 1; ++dk) {
          auto it = grid.cells.find(grid.key({base[0] + di, base[1] + dj, base[2] + dk}));
          if (it == grid.cells.end()) continue;
          for (std::size_t q : it->second) {
            double d2 = 0;
            for (int k = 0; k < 3; ++k) {
              double v = placed[q][k] - c[k];
              if (box.periodic[k]) v -= box.length(k) * std::round(v / box.length(k));
              d2 += v * v;
            }
            if (d2 < std::pow(placed[q][3] + r, 2)) return true;
          }
        }
    return false;
  };
  for (std::size_t n = 0; n < count_; ++n) {
    const double r = 0.5 * diameters[n];
    bool done = false;
    for (std::size_t attempt = 0; attempt < attempts_ && !done; ++attempt) {
      std::array<double, 3> c;
      for (int k = 0; k < 3; ++k) {
        const double margin = box.periodic[k] ? 0.0 : r;  // inside the box, not through a wall
        c[k] = lower_[k] + margin + unit(rng) * (upper_[k] - lower_[k] - 2 * margin);
      }
      // With periodic images, wrapping into the grid's cells keeps neighbours findable.
      std::array<double, 3> cell_pos = c;
      for (int k = 0; k < 3; ++k)
        if (box.periodic[k]) cell_pos[k] -= std::floor((c[k] - box.lower[k]) / box.length(k)) * box.length(k);
      if (overlaps(cell_pos, r)) continue;
      placed.push_back({cell_pos[0], cell_pos[1], cell_pos[2], r});
      grid.cells[grid.key({grid.index(cell_pos[0], 0), grid.index(cell_pos[1], 1), grid.index(cell_pos[2], 2)})].push_back(
          placed.size() - 1);
      done = true;
    }
    if (!done)
      throw ParameterError({"/count", fmt::format("placed {} of {} spheres: the box is too full", n, count_),
                            {"enlarge the box (lower/upper) or place fewer spheres; random placement jams near a packing fraction of 0.3"}});
  }
  std::uniform_real_distribution<double> spread(-spread_, spread_);
  auto& p = state.particles;
  p.reserve(p.size() + count_);
  for (const auto& s : placed) {
    ParticleSeed seed;
    for (int k = 0; k < 3; ++k) seed.position[k] = s[k], seed.velocity[k] = spread_ > 0 ? spread(rng) : 0.0;
    seed.radius = s[3];
    seed.material = material;
    p.add(seed, state.materials[material].density);
  }
}

}  // namespace quicksand::sources
