#include "quicksand/dem/neighbour_list.hpp"

#include "quicksand/errors.hpp"
#include "quicksand/parallel/threads.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace quicksand::dem {

namespace {

constexpr std::uint32_t no_particle = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint64_t wall_flag = std::uint64_t{1} << 63;

double max_radius(const ParticleArrays& p) {
  double r = 0;
  for (std::size_t i = 0; i < p.size(); ++i) r = std::max(r, p.radius[i]);
  return r;
}

// History entries of the last build, sorted by key, for lookup by the new lists.
struct HistoryIndex {
  std::vector<std::size_t> order;
  const std::vector<std::uint64_t>* a;
  const std::vector<std::uint64_t>* b;
  HistoryIndex(const std::vector<std::uint64_t>& ka, const std::vector<std::uint64_t>& kb) : a(&ka), b(&kb) {
    order.resize(ka.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t l, std::size_t r) { return std::tie(ka[l], kb[l]) < std::tie(ka[r], kb[r]); });
  }
  // Index of the entry with key (ka, kb), or npos.
  std::size_t find(std::uint64_t ka, std::uint64_t kb) const {
    auto it = std::lower_bound(order.begin(), order.end(), std::make_pair(ka, kb),
                               [&](std::size_t e, const std::pair<std::uint64_t, std::uint64_t>& k) {
                                 return std::tie((*a)[e], (*b)[e]) < std::tie(k.first, k.second);
                               });
    if (it == order.end() || (*a)[*it] != ka || (*b)[*it] != kb) return std::string::npos;
    return *it;
  }
};

}  // namespace

NeighbourList::NeighbourList(NeighbourSettings settings) : settings_(settings) {
  pairs_.stride = settings_.history_size;
  wall_pairs_.stride = settings_.history_size;
}

bool NeighbourList::needs_rebuild(const ParticleArrays& p, const Domain& domain) const {
  if (builds_ == 0 || x0_.size() != p.size() || wall0_.size() != domain.walls.size()) return true;
  const double limit = 0.25 * settings_.skin * settings_.skin;  // (skin/2)^2
  const std::size_t n = p.size();
  int moved = 0;  // an "or" over the particles: the same answer whatever the threads
#pragma omp parallel for schedule(static) reduction(| : moved) if (n >= parallel::threshold())
  for (std::size_t i = 0; i < n; ++i) {
    const double dx = p.x[i] - x0_[i], dy = p.y[i] - y0_[i], dz = p.z[i] - z0_[i];
    moved |= !(dx * dx + dy * dy + dz * dz <= limit);  // NaN too: build() refuses it
  }
  if (moved) return true;
  for (std::size_t w = 0; w < wall0_.size(); ++w) {  // only motion along the normal matters
    double along = 0;
    for (int k = 0; k < 3; ++k) along += (domain.walls[w].point[k] - wall0_[w][k]) * domain.walls[w].normal[k];
    if (along * along > limit) return true;
  }
  return false;
}

void NeighbourList::wrap(ParticleArrays& p, const Box& box) const {
  std::vector<double>* pos[3] = {&p.x, &p.y, &p.z};
  for (int k = 0; k < 3; ++k) {
    if (!box.periodic[k]) continue;
    const double lo = box.lower[k], len = box.length(k);
    for (std::size_t i = 0; i < p.size(); ++i) {
      double& v = (*pos[k])[i];
      if (v < lo || v >= lo + len) v -= std::floor((v - lo) / len) * len;
      // Far outside (the formula above loses every digit at 1e17 periods): wrap exactly.
      if (!(v >= lo && v < lo + len) && std::isfinite(v)) {
        v = lo + std::fmod(v - lo, len);
        if (v < lo) v += len;
        if (!(v < lo + len)) v = lo;
      }
    }
  }
}

void NeighbourList::make_ghosts(ParticleArrays& p, const Box& box, double reach) const {
  p.clear_ghosts();
  std::vector<double>* pos[3] = {&p.x, &p.y, &p.z};
  for (int k = 0; k < 3; ++k) {
    if (!box.periodic[k]) continue;
    const double len = box.length(k);
    if (len < 2 * reach * (1 - 1e-12))  // exactly twice is allowed despite rounding
      throw std::invalid_argument(fmt::format(
          "the periodic length along {} ({} m) is less than twice the interaction distance ({} m)",
          "xyz"[k], len, reach));
    // Axis by axis over locals and the ghosts made so far, so edges and corners get images too.
    const std::size_t n = p.total();
    for (std::size_t s = 0; s < n; ++s) {
      const double v = (*pos[k])[s];
      const bool ghost = s >= p.size();
      const std::size_t own = ghost ? p.owner[s - p.size()] : s;
      std::array<double, 3> base = ghost ? p.ghost_shift[s - p.size()] : std::array<double, 3>{0, 0, 0};
      if (v < box.lower[k] + reach) {
        auto shift = base;
        shift[k] += len;
        p.add_ghost(own, shift);
      }
      if (v >= box.upper[k] - reach) {
        auto shift = base;
        shift[k] -= len;
        p.add_ghost(own, shift);
      }
    }
  }
}

void NeighbourList::bin(const ParticleArrays& p, double cell) {
  const std::size_t n = p.total();
  std::array<double, 3> lo{}, hi{};
  const std::vector<double>* pos[3] = {&p.x, &p.y, &p.z};
  for (int k = 0; k < 3; ++k) {
    const auto [mn, mx] = std::minmax_element(pos[k]->begin(), pos[k]->end());
    lo[k] = *mn;
    hi[k] = *mx;
  }
  // Cells at least `cell` wide, and not more than a few per particle (a stray particle far away
  // must not make the grid huge). Every span is finite here (check_finite), so this ends.
  cell_ = cell > 0 ? cell : std::numeric_limits<double>::min();  // 0 / 0 would never fit
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(hi[k] - lo[k]))  // e.g. one particle at -1e308, another at +1e308
      throw RunDiverged(fmt::format("the particles span more than the largest double along {} ({:.3g} to {:.3g} m)",
                                    "xyz"[k], lo[k], hi[k]));
  for (;;) {
    double count = 1;
    for (int k = 0; k < 3; ++k) count *= std::floor((hi[k] - lo[k]) / cell_) + 1;
    if (count <= 8.0 * static_cast<double>(n) + 1000) break;
    cell_ *= 1.5;
  }
  grid_lower_ = lo;
  for (int k = 0; k < 3; ++k) cells_[k] = static_cast<std::int64_t>(std::floor((hi[k] - lo[k]) / cell_)) + 1;
  cell_head_.assign(static_cast<std::size_t>(cells_[0] * cells_[1] * cells_[2]), no_particle);
  cell_next_.resize(n);
  cell_of_.resize(n);
  for (std::size_t s = n; s-- > 0;) {  // reverse, so each cell lists its particles in index order
    std::int64_t c[3];
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp<std::int64_t>(static_cast<std::int64_t>(((*pos[k])[s] - lo[k]) / cell_), 0, cells_[k] - 1);
    const auto index = static_cast<std::uint32_t>((c[2] * cells_[1] + c[1]) * cells_[0] + c[0]);
    cell_of_[s] = index;
    cell_next_[s] = cell_head_[index];
    cell_head_[index] = static_cast<std::uint32_t>(s);
  }
}

void NeighbourList::reorder(ParticleArrays& p) {
  std::vector<std::uint32_t> order(p.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return cell_of_[a] < cell_of_[b]; });
  p.permute(order);
}

// The candidate pairs whose first particle `a` is in [first, last), in the order of a, appended
// to out_i and out_j.
void NeighbourList::list_pairs(const ParticleArrays& p, std::size_t first, std::size_t last,
                               std::vector<std::uint32_t>& out_i, std::vector<std::uint32_t>& out_j) const {
  const std::size_t local = p.size();
  const double skin = settings_.skin;
  const std::int64_t nx = cells_[0], ny = cells_[1], nz = cells_[2];
  for (std::size_t a = first; a < last; ++a) {
    const std::uint32_t c = cell_of_[a];
    const std::int64_t cx = c % nx, cy = (c / nx) % ny, cz = c / (nx * ny);
    for (std::int64_t dz = -1; dz <= 1; ++dz) {
      const std::int64_t z = cz + dz;
      if (z < 0 || z >= nz) continue;
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const std::int64_t y = cy + dy;
        if (y < 0 || y >= ny) continue;
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          const std::int64_t x = cx + dx;
          if (x < 0 || x >= nx) continue;
          for (std::uint32_t b = cell_head_[static_cast<std::size_t>((z * ny + y) * nx + x)]; b != no_particle;
               b = cell_next_[b]) {
            if (b <= a) continue;
            const bool a_local = a < local, b_local = b < local;
            if (!a_local && !b_local) continue;
            if (p.body[a] >= 0 && p.body[a] == p.body[b]) continue;  // members of one plate
            const std::size_t l = a_local ? a : b, o = a_local ? b : a;  // o: the other one
            if (!b_local || !a_local) {
              if (p.tag[l] >= p.tag[o]) continue;  // the ghost pair is kept from the smaller tag
            }
            const double rx = p.x[b] - p.x[a], ry = p.y[b] - p.y[a], rz = p.z[b] - p.z[a];
            const double reach = p.radius[a] + p.radius[b] + skin;
            if (rx * rx + ry * ry + rz * rz >= reach * reach) continue;
            out_i.push_back(static_cast<std::uint32_t>(a_local && b_local ? a : l));
            out_j.push_back(static_cast<std::uint32_t>(a_local && b_local ? b : o));
          }
        }
      }
    }
  }
}

// Each thread lists the pairs of a contiguous range of first particles; the ranges are then
// joined in order, so the list is the serial one whatever the threads.
void NeighbourList::make_pairs(const ParticleArrays& p) {
  const std::size_t threads = p.total() >= parallel::threshold() ? parallel::threads_in_use() : 1;
  std::vector<std::vector<std::uint32_t>> found_i(threads), found_j(threads);
#pragma omp parallel num_threads(threads)
  {
    const auto [first, last] = parallel::my_share(p.total());
    const std::size_t me = parallel::my_thread();
    found_i[me].reserve(8 * (last - first));
    found_j[me].reserve(8 * (last - first));
    list_pairs(p, first, last, found_i[me], found_j[me]);
  }
  pairs_.i.clear();
  pairs_.j.clear();
  for (std::size_t t = 0; t < threads; ++t) {
    pairs_.i.insert(pairs_.i.end(), found_i[t].begin(), found_i[t].end());
    pairs_.j.insert(pairs_.j.end(), found_j[t].begin(), found_j[t].end());
  }
}

void NeighbourList::pair_walls(const ParticleArrays& p, const Domain& domain) {
  wall_pairs_.particle.clear();
  wall_pairs_.wall.clear();
  for (std::size_t w = 0; w < domain.walls.size(); ++w) {
    const Wall& wall = domain.walls[w];
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.body[i] >= 0) continue;  // plates are not held by walls
      const double s = (p.x[i] - wall.point[0]) * wall.normal[0] + (p.y[i] - wall.point[1]) * wall.normal[1] +
                       (p.z[i] - wall.point[2]) * wall.normal[2];
      if (s < p.radius[i] + settings_.skin) {
        wall_pairs_.particle.push_back(static_cast<std::uint32_t>(i));
        wall_pairs_.wall.push_back(static_cast<std::uint32_t>(w));
      }
    }
  }
}

// A non-finite position or radius would make the binning loop forever (a NaN cell count never
// fits) or index outside the cells: refused, naming the first such particle.
void NeighbourList::check_finite(const ParticleArrays& p) const {
  if (!std::isfinite(settings_.skin) || settings_.skin < 0)
    throw RunDiverged(fmt::format("the neighbour skin is {} m, not a finite length", settings_.skin));
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]) || !std::isfinite(p.z[i]) || !std::isfinite(p.radius[i]) ||
        !(p.radius[i] >= 0))
      throw RunDiverged(fmt::format("particle {} (tag {}) is at ({}, {}, {}) m with radius {} m: not finite", i, p.tag[i],
                                    p.x[i], p.y[i], p.z[i], p.radius[i]));
}

// Each pair's history, keyed by its tags and turned to point from the smaller tag to the larger
// (a list orients it from i to j: swapping the two negates it).
void NeighbourList::append_keyed(const ParticleArrays& p, parallel::KeyedHistory& keyed) const {
  const std::size_t h = settings_.history_size;
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const auto ta = p.tag[pairs_.i[k]], tb = p.tag[pairs_.j[k]];
    keyed.a.push_back(std::min(ta, tb));
    keyed.b.push_back(std::max(ta, tb));
    const double sign = ta < tb ? 1.0 : -1.0;
    for (std::size_t q = 0; q < h; ++q) keyed.values.push_back(sign * pairs_.history[k * h + q]);
  }
  for (std::size_t k = 0; k < wall_pairs_.size(); ++k) {
    keyed.a.push_back(p.tag[wall_pairs_.particle[k]]);
    keyed.b.push_back(wall_flag | wall_pairs_.wall[k]);
    keyed.values.insert(keyed.values.end(), wall_pairs_.history.begin() + static_cast<std::ptrdiff_t>(k * h),
                        wall_pairs_.history.begin() + static_cast<std::ptrdiff_t>((k + 1) * h));
  }
}

parallel::KeyedHistory NeighbourList::keyed_history(const ParticleArrays& p) const {
  parallel::KeyedHistory keyed;
  keyed.stride = settings_.history_size;
  if (keyed.stride > 0) append_keyed(p, keyed);
  return keyed;
}

void NeighbourList::distribute(ParticleArrays& p, const Domain& domain, parallel::Decomposition& split) {
  parallel::KeyedHistory keyed = keyed_history(p);
  split_ = &split;
  p.clear_ghosts();
  wrap(p, domain.box);
  split.balance(p, interaction_distance(p));  // every rank holds every particle: the same cuts
  split.keep_own(p, keyed);
  for (auto* v : {&pairs_.i, &pairs_.j, &wall_pairs_.particle, &wall_pairs_.wall}) v->clear();
  seeded_ = std::move(keyed);
  build(p, domain);
}

double NeighbourList::interaction_distance(const ParticleArrays& p) const {
  const double r = max_radius(p);
  return 2 * (split_ ? split_->comm().max(r) : r) + settings_.skin;
}

void NeighbourList::build(ParticleArrays& p, const Domain& domain) {
  check_finite(p);
  const std::size_t h = settings_.history_size;
  // Remember the history of the current lists by tags, before indices change.
  parallel::KeyedHistory keyed = std::exchange(seeded_, {});
  keyed.stride = h;
  if (h > 0 && builds_ > 0) append_keyed(p, keyed);
  const double reach = interaction_distance(p);
  p.clear_ghosts();
  wrap(p, domain.box);
  if (split_) {
    if (split_->imbalance(p) > split_->imbalance_threshold()) split_->balance(p, reach);
    split_->migrate(p, keyed);
  }
  if (settings_.reorder_every > 0 && builds_ % settings_.reorder_every == 0 && p.size() > 0) {
    bin(p, reach);
    reorder(p);
  }
  if (split_)
    split_->make_ghosts(p, reach);
  else
    make_ghosts(p, domain.box, reach);
  if (p.total() > 0) {
    bin(p, reach);
    make_pairs(p);
  } else {
    pairs_.i.clear();
    pairs_.j.clear();
  }
  pair_walls(p, domain);
  carry_history(p, keyed);
  ++pairs_.generation;
  // The reference positions for the displacement check.
  x0_.assign(p.x.begin(), p.x.begin() + static_cast<std::ptrdiff_t>(p.size()));
  y0_.assign(p.y.begin(), p.y.begin() + static_cast<std::ptrdiff_t>(p.size()));
  z0_.assign(p.z.begin(), p.z.begin() + static_cast<std::ptrdiff_t>(p.size()));
  wall0_.clear();
  for (const auto& w : domain.walls) wall0_.push_back(w.point);
  ++builds_;
}

void NeighbourList::carry_history(const ParticleArrays& p, const parallel::KeyedHistory& keyed) {
  const std::size_t h = settings_.history_size;
  pairs_.history.assign(pairs_.size() * h, 0.0);
  wall_pairs_.history.assign(wall_pairs_.size() * h, 0.0);
  pairs_.normal_force.assign(pairs_.size(), 0.0);
  pairs_.tangential_force.assign(pairs_.size(), 0.0);
  wall_pairs_.normal_force.assign(wall_pairs_.size(), 0.0);
  wall_pairs_.tangential_force.assign(wall_pairs_.size(), 0.0);
  clear_sliding_state();
  if (h == 0 || keyed.size() == 0) return;
  const HistoryIndex index(keyed.a, keyed.b);
  auto copy = [&](std::size_t entry, std::vector<double>& to, std::size_t k, double sign) {
    if (entry == std::string::npos) return;
    for (std::size_t q = 0; q < h; ++q) to[k * h + q] = sign * keyed.values[entry * h + q];
  };
  const std::size_t n = pairs_.size();
#pragma omp parallel for schedule(static) if (n >= parallel::threshold())
  for (std::size_t k = 0; k < n; ++k) {
    const auto ta = p.tag[pairs_.i[k]], tb = p.tag[pairs_.j[k]];
    copy(index.find(std::min(ta, tb), std::max(ta, tb)), pairs_.history, k, ta < tb ? 1.0 : -1.0);
  }
  for (std::size_t k = 0; k < wall_pairs_.size(); ++k)
    copy(index.find(p.tag[wall_pairs_.particle[k]], wall_flag | wall_pairs_.wall[k]), wall_pairs_.history, k, 1.0);
}

void NeighbourList::save(io::BinaryWriter& out) const {
  save_lists(out, {pairs_, wall_pairs_, x0_, y0_, z0_, wall0_, builds_});
}

void NeighbourList::save_lists(io::BinaryWriter& out, const ListsView& v) {
  for (const auto* l : {&v.pairs.i, &v.pairs.j, &v.walls.particle, &v.walls.wall}) out.vector(*l);
  for (const auto* l : {&v.pairs.history, &v.pairs.normal_force, &v.pairs.tangential_force, &v.walls.history,
                        &v.walls.normal_force, &v.walls.tangential_force, &v.x0, &v.y0, &v.z0})
    out.vector(*l);
  out.vector(v.wall0);
  out.value(v.builds);
}

void NeighbourList::save_contacts(io::BinaryWriter& out, const ParticleArrays& p) const {
  save_contacts_of(out, p, {pairs_, wall_pairs_, x0_, y0_, z0_, wall0_, builds_});
}

void NeighbourList::save_contacts_of(io::BinaryWriter& out, const ParticleArrays& p, const ListsView& v) {
  const std::size_t h = v.pairs.stride;
  auto local = [&](std::uint32_t k) { return k < p.size() ? k : p.owner[k - p.size()]; };
  auto carries = [&](const std::vector<double>& history, const std::vector<double>& force, std::size_t k) {
    bool any = force[k] != 0.0;
    for (std::size_t q = 0; q < h; ++q) any = any || history[k * h + q] != 0.0;
    return any;
  };
  PairList pairs;
  WallPairList walls;
  pairs.stride = walls.stride = h;
  for (std::size_t k = 0; k < v.pairs.size(); ++k) {
    if (!carries(v.pairs.history, v.pairs.normal_force, k)) continue;
    pairs.i.push_back(local(v.pairs.i[k])), pairs.j.push_back(local(v.pairs.j[k]));
    pairs.history.insert(pairs.history.end(), v.pairs.history.begin() + k * h, v.pairs.history.begin() + (k + 1) * h);
    pairs.normal_force.push_back(v.pairs.normal_force[k]), pairs.tangential_force.push_back(v.pairs.tangential_force[k]);
  }
  for (std::size_t k = 0; k < v.walls.size(); ++k) {
    if (!carries(v.walls.history, v.walls.normal_force, k)) continue;
    walls.particle.push_back(v.walls.particle[k]), walls.wall.push_back(v.walls.wall[k]);
    walls.history.insert(walls.history.end(), v.walls.history.begin() + k * h, v.walls.history.begin() + (k + 1) * h);
    walls.normal_force.push_back(v.walls.normal_force[k]), walls.tangential_force.push_back(v.walls.tangential_force[k]);
  }
  save_lists(out, {pairs, walls, v.x0, v.y0, v.z0, v.wall0, v.builds});
}

void NeighbourList::restore(io::BinaryReader& in, std::size_t particles, std::size_t walls) {
  for (auto* v : {&pairs_.i, &pairs_.j, &wall_pairs_.particle, &wall_pairs_.wall}) in.vector(*v);
  for (auto* v : {&pairs_.history, &pairs_.normal_force, &pairs_.tangential_force, &wall_pairs_.history,
                  &wall_pairs_.normal_force, &wall_pairs_.tangential_force, &x0_, &y0_, &z0_})
    in.vector(*v);
  in.vector(wall0_);
  in.value(builds_);
  check_restored(particles, walls);
  clear_sliding_state();
  ++pairs_.generation;
}

namespace {
[[noreturn]] void damaged(const std::string& what) { throw io::CheckpointError("damaged checkpoint: " + what); }

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}
}  // namespace

// Lists of equal lengths, history of the contact model's stride, indices in range, finite values.
void NeighbourList::check_restored(std::size_t particles, std::size_t walls) const {
  const std::size_t n = pairs_.i.size(), m = wall_pairs_.particle.size(), h = settings_.history_size;
  if (pairs_.j.size() != n || pairs_.normal_force.size() != n || pairs_.tangential_force.size() != n)
    damaged(fmt::format("the pair list has {} first, {} second particles and {} and {} forces", n, pairs_.j.size(),
                        pairs_.normal_force.size(), pairs_.tangential_force.size()));
  if (wall_pairs_.wall.size() != m || wall_pairs_.normal_force.size() != m || wall_pairs_.tangential_force.size() != m)
    damaged(fmt::format("the wall pair list has {} particles, {} walls and {} and {} forces", m, wall_pairs_.wall.size(),
                        wall_pairs_.normal_force.size(), wall_pairs_.tangential_force.size()));
  if (pairs_.history.size() != n * h || wall_pairs_.history.size() != m * h)
    damaged(fmt::format("the contact history has {} and {} values for {} pairs and {} wall pairs of {} each (the "
                        "contact model's)", pairs_.history.size(), wall_pairs_.history.size(), n, m, h));
  for (std::size_t k = 0; k < n; ++k)
    if (pairs_.i[k] >= particles || pairs_.j[k] >= particles || pairs_.i[k] == pairs_.j[k])
      damaged(fmt::format("pair {} joins particles {} and {}; there are {}", k, pairs_.i[k], pairs_.j[k], particles));
  for (std::size_t k = 0; k < m; ++k)
    if (wall_pairs_.particle[k] >= particles || wall_pairs_.wall[k] >= walls)
      damaged(fmt::format("wall pair {} joins particle {} of {} and wall {} of {}", k, wall_pairs_.particle[k], particles,
                          wall_pairs_.wall[k], walls));
  if (y0_.size() != x0_.size() || z0_.size() != x0_.size())
    damaged(fmt::format("the reference positions have {}, {} and {} entries", x0_.size(), y0_.size(), z0_.size()));
  for (const auto* v : {&pairs_.history, &pairs_.normal_force, &pairs_.tangential_force, &wall_pairs_.history,
                        &wall_pairs_.normal_force, &wall_pairs_.tangential_force, &x0_, &y0_, &z0_})
    if (!all_finite(*v)) damaged("the neighbour lists hold a non-finite force, history or reference position");
  for (const auto& w : wall0_)
    if (!std::isfinite(w[0]) || !std::isfinite(w[1]) || !std::isfinite(w[2]))
      damaged("the neighbour lists hold a non-finite wall reference point");
}

void NeighbourList::clear_sliding_state() {
  pairs_.tangential_vector.assign(3 * pairs_.size(), 0.0);
  pairs_.sliding.assign(pairs_.size(), 0);
  wall_pairs_.tangential_vector.assign(3 * wall_pairs_.size(), 0.0);
  wall_pairs_.sliding.assign(wall_pairs_.size(), 0);
}

}  // namespace quicksand::dem
