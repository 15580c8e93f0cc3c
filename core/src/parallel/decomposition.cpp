#include "quicksand/parallel/decomposition.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace quicksand::parallel {

namespace {
constexpr double infinity = std::numeric_limits<double>::infinity();

// Tags as doubles, bit for bit, in the messages.
double bits(std::uint64_t v) { return std::bit_cast<double>(v); }
std::uint64_t tag_of(double d) { return std::bit_cast<std::uint64_t>(d); }

// Where each local particle's tag is, for finding the carrier of a history entry.
struct TagIndex {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> sorted;
  explicit TagIndex(const ParticleArrays& p) {
    sorted.reserve(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) sorted.emplace_back(p.tag[i], static_cast<std::uint32_t>(i));
    std::sort(sorted.begin(), sorted.end());
  }
  // The local index of `tag`, or -1.
  std::int64_t find(std::uint64_t tag) const {
    auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(tag, std::uint32_t{0}));
    return it != sorted.end() && it->first == tag ? static_cast<std::int64_t>(it->second) : -1;
  }
};

void put(std::string& out, const double* v, std::size_t n) {
  out.append(reinterpret_cast<const char*>(v), n * sizeof(double));
}
}  // namespace

std::array<int, 3> choose_bricks(int ranks, const Box& box, bool split_z, double height) {
  const double lx = box.length(0), ly = box.length(1);
  const double lz = box.periodic[2] ? box.length(2) : height;
  std::array<int, 3> best{ranks, 1, 1};
  double best_surface = std::numeric_limits<double>::max();
  int best_most = ranks;  // a tie goes to the split with the fewest bricks along one axis
  for (int bx = 1; bx <= ranks; ++bx) {
    if (ranks % bx) continue;
    for (int by = 1; by <= ranks / bx; ++by) {
      if ((ranks / bx) % by) continue;
      const int bz = ranks / bx / by;
      if (bz > 1 && !split_z) continue;
      // Ghost surface per brick: the faces that are cut (a single brick along an axis has none).
      const double wx = lx / bx, wy = ly / by, wz = lz / bz;
      const double surface = (bx > 1 ? wy * wz : 0) + (by > 1 ? wx * wz : 0) + (bz > 1 ? wx * wy : 0);
      const int most = std::max({bx, by, bz});
      const bool tie = std::abs(surface - best_surface) <= 1e-9 * best_surface;
      if ((!tie && surface < best_surface) || (tie && (most < best_most || (most == best_most && bx > best[0]))))
        best_surface = surface, best = {bx, by, bz}, best_most = most;
    }
  }
  return best;
}

std::vector<double> balanced_cuts(const Communicator& comm, const std::vector<double>& values, int bricks,
                                  double lower, double upper, double narrowest) {
  std::vector<double> cuts(static_cast<std::size_t>(bricks) + 1);
  cuts.front() = lower, cuts.back() = upper;
  if (bricks == 1) return cuts;
  constexpr std::size_t bins = 4096;
  const double width = (upper - lower) / static_cast<double>(bins);
  std::vector<double> count(bins, 0.0);
  for (const double v : values) {
    const auto b = static_cast<std::size_t>(std::clamp((v - lower) / width, 0.0, static_cast<double>(bins - 1)));
    count[b] += 1;
  }
  comm.sum(count);  // the same counts, hence the same cuts, on every rank
  const double total = std::accumulate(count.begin(), count.end(), 0.0);
  double seen = 0;
  std::size_t b = 0;
  for (int j = 1; j < bricks; ++j) {
    const double wanted = total * j / bricks;
    while (b < bins && seen + count[b] <= wanted) seen += count[b++];
    cuts[static_cast<std::size_t>(j)] = lower + width * static_cast<double>(b);
  }
  // No slab narrower than `narrowest` where the extent allows it.
  if (upper - lower >= narrowest * bricks)
    for (int j = 1; j < bricks; ++j) {
      auto& c = cuts[static_cast<std::size_t>(j)];
      c = std::clamp(c, cuts[static_cast<std::size_t>(j) - 1] + narrowest, upper - narrowest * (bricks - j));
    }
  return cuts;
}

Decomposition::Decomposition(const Communicator& comm, const Box& box, std::array<int, 3> bricks,
                             std::array<double, 2> open_extent, double imbalance_threshold)
    : comm_(comm), box_(box), bricks_(bricks), threshold_(imbalance_threshold) {
  if (bricks[0] * bricks[1] * bricks[2] != comm.size())
    throw std::invalid_argument(fmt::format("{} x {} x {} bricks for {} ranks", bricks[0], bricks[1], bricks[2], comm.size()));
  me_ = coordinates(comm.rank());
  for (int k = 0; k < 3; ++k) {
    const double lo = box.periodic[k] ? box.lower[k] : open_extent[0];
    const double hi = box.periodic[k] ? box.upper[k] : open_extent[1];
    auto& c = cuts_[k];
    c.resize(static_cast<std::size_t>(bricks[k]) + 1);
    for (int j = 0; j <= bricks[k]; ++j) c[static_cast<std::size_t>(j)] = lo + (hi - lo) * j / bricks[k];
    if (!box.periodic[k]) c.front() = -infinity, c.back() = infinity;
  }
}

std::array<int, 3> Decomposition::coordinates(int rank) const {
  return {rank % bricks_[0], (rank / bricks_[0]) % bricks_[1], rank / (bricks_[0] * bricks_[1])};
}

int Decomposition::rank_at(std::array<int, 3> c) const { return (c[2] * bricks_[1] + c[1]) * bricks_[0] + c[0]; }

double Decomposition::wrapped(int k, double v) const {
  if (!box_.periodic[k]) return v;
  const double lo = box_.lower[k], len = box_.length(k);
  if (v >= lo && v < lo + len) return v;
  const double w = v - std::floor((v - lo) / len) * len;
  return (w >= lo && w < lo + len) ? w : lo;
}

int Decomposition::brick_along(int k, double v) const {
  const auto& c = cuts_[k];
  const auto it = std::upper_bound(c.begin() + 1, c.end() - 1, v);  // the first interior cut above v
  return static_cast<int>(it - (c.begin() + 1));
}

int Decomposition::owner_of(double x, double y, double z) const {
  return rank_at({brick_along(0, wrapped(0, x)), brick_along(1, wrapped(1, y)), brick_along(2, wrapped(2, z))});
}

void Decomposition::balance(const ParticleArrays& p, double narrowest) {
  const std::vector<double>* pos[3] = {&p.x, &p.y, &p.z};
  for (int k = 0; k < 3; ++k) {
    if (bricks_[k] == 1) continue;
    std::vector<double> v(pos[k]->begin(), pos[k]->begin() + static_cast<std::ptrdiff_t>(p.size()));
    for (auto& c : v) c = wrapped(k, c);
    double lo = box_.lower[k], hi = box_.upper[k];
    if (!box_.periodic[k]) {
      lo = comm_.min(v.empty() ? infinity : *std::min_element(v.begin(), v.end()));
      hi = comm_.max(v.empty() ? -infinity : *std::max_element(v.begin(), v.end()));
      if (!(hi > lo)) continue;  // nothing to split by
      hi += 1e-9 * (hi - lo);
    }
    cuts_[k] = balanced_cuts(comm_, v, bricks_[k], lo, hi, narrowest);
    if (!box_.periodic[k]) cuts_[k].front() = -infinity, cuts_[k].back() = infinity;
  }
}

double Decomposition::imbalance(const ParticleArrays& p) const {
  const double n = static_cast<double>(p.size());
  const double largest = comm_.max(n), total = comm_.sum(n);
  return total > 0 ? largest * comm_.size() / total : 1.0;
}

void Decomposition::keep_own(ParticleArrays& p, KeyedHistory& history) const {
  std::vector<std::uint8_t> keep(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) keep[i] = owner_of(p.x[i], p.y[i], p.z[i]) == comm_.rank();
  const TagIndex where(p);
  KeyedHistory mine;
  mine.stride = history.stride;
  for (std::size_t e = 0; e < history.size(); ++e) {
    const auto i = where.find(history.a[e]);
    if (i < 0 || !keep[static_cast<std::size_t>(i)]) continue;
    mine.a.push_back(history.a[e]), mine.b.push_back(history.b[e]);
    mine.values.insert(mine.values.end(), history.values.begin() + static_cast<std::ptrdiff_t>(e * history.stride),
                       history.values.begin() + static_cast<std::ptrdiff_t>((e + 1) * history.stride));
  }
  p.keep_locals(keep);
  history = std::move(mine);
}

// Message to each rank: particle count, records, entry count, entries (a, b, values).
void Decomposition::migrate(ParticleArrays& p, KeyedHistory& history) const {
  const auto ranks = static_cast<std::size_t>(comm_.size());
  const std::size_t record = ParticleArrays::record_size(), h = history.stride;
  std::vector<int> dest(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) dest[i] = owner_of(p.x[i], p.y[i], p.z[i]);
  std::vector<std::vector<double>> particles(ranks), entries(ranks);
  std::vector<double> counts(ranks, 0.0), entry_counts(ranks, 0.0);
  std::vector<std::uint8_t> keep(p.size(), 1);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (dest[i] == comm_.rank()) continue;
    keep[i] = 0;
    p.pack(i, particles[static_cast<std::size_t>(dest[i])]);
    counts[static_cast<std::size_t>(dest[i])] += 1;
  }
  const TagIndex where(p);
  KeyedHistory stay;
  stay.stride = h;
  for (std::size_t e = 0; e < history.size(); ++e) {
    const auto i = where.find(history.a[e]);
    if (i < 0) continue;  // its carrier is not here: a pair this rank no longer lists
    const auto* v = history.values.data() + e * h;
    const int to = dest[static_cast<std::size_t>(i)];
    if (to == comm_.rank()) {
      stay.a.push_back(history.a[e]), stay.b.push_back(history.b[e]), stay.values.insert(stay.values.end(), v, v + h);
      continue;
    }
    auto& out = entries[static_cast<std::size_t>(to)];
    out.push_back(bits(history.a[e])), out.push_back(bits(history.b[e]));
    out.insert(out.end(), v, v + h);
    entry_counts[static_cast<std::size_t>(to)] += 1;
  }
  std::vector<std::string> out(ranks);
  for (std::size_t r = 0; r < ranks; ++r) {
    if (static_cast<int>(r) == comm_.rank()) continue;
    put(out[r], &counts[r], 1), put(out[r], particles[r].data(), particles[r].size());
    put(out[r], &entry_counts[r], 1), put(out[r], entries[r].data(), entries[r].size());
  }
  const std::vector<std::string> in = comm_.all_to_all(out);
  p.keep_locals(keep);
  for (std::size_t r = 0; r < ranks; ++r) {
    if (static_cast<int>(r) == comm_.rank() || in[r].empty()) continue;
    std::vector<double> m(in[r].size() / sizeof(double));
    std::memcpy(m.data(), in[r].data(), m.size() * sizeof(double));
    std::size_t at = 0;
    const auto n = static_cast<std::size_t>(m[at++]);
    for (std::size_t q = 0; q < n; ++q, at += record) p.append_local(m.data() + at);
    const auto ne = static_cast<std::size_t>(m[at++]);
    for (std::size_t q = 0; q < ne; ++q, at += 2 + h) {
      stay.a.push_back(tag_of(m[at])), stay.b.push_back(tag_of(m[at + 1]));
      stay.values.insert(stay.values.end(), m.begin() + static_cast<std::ptrdiff_t>(at + 2),
                         m.begin() + static_cast<std::ptrdiff_t>(at + 2 + h));
    }
  }
  history = std::move(stay);
}

void Decomposition::make_ghosts(ParticleArrays& p, double reach) {
  p.clear_ghosts();
  swaps_.clear();
  std::string why;
  for (int k = 0; k < 3; ++k) {
    const auto& c = cuts_[k];
    const double lo = c[static_cast<std::size_t>(me_[k])], hi = c[static_cast<std::size_t>(me_[k]) + 1];
    if (box_.periodic[k] && box_.length(k) < 2 * reach * (1 - 1e-12))
      why = fmt::format("the periodic length along {} ({} m) is less than twice the interaction distance ({} m)",
                        "xyz"[k], box_.length(k), reach);
    else if (bricks_[k] > 1 && hi - lo < reach)
      why = fmt::format("a brick along {} is {:.4g} m wide, less than the interaction distance ({:.4g} m): {} bricks "
                        "along {} are too many for this box; run on fewer ranks", "xyz"[k], hi - lo, reach,
                        bricks_[k], "xyz"[k]);
  }
  if (comm_.any(!why.empty()))
    throw std::invalid_argument(why.empty() ? "another rank's brick is thinner than the interaction distance" : why);
  const std::vector<double>* pos[3] = {&p.x, &p.y, &p.z};
  const std::size_t record = ParticleArrays::record_size();
  for (int k = 0; k < 3; ++k) {
    if (bricks_[k] == 1 && !box_.periodic[k]) continue;
    const double lo = cuts_[k][static_cast<std::size_t>(me_[k])], hi = cuts_[k][static_cast<std::size_t>(me_[k]) + 1];
    const std::size_t before = p.total();  // the second direction does not resend the first's ghosts
    for (const int dir : {-1, +1}) {
      Swap s;
      auto neighbour = [&](int step, std::array<double, 3>* shift) {
        std::array<int, 3> n = me_;
        n[k] += step;
        if (n[k] < 0 || n[k] >= bricks_[k]) {
          if (!box_.periodic[k]) return -1;
          if (shift) (*shift)[k] = n[k] < 0 ? box_.length(k) : -box_.length(k);
          n[k] = (n[k] + bricks_[k]) % bricks_[k];
        }
        return rank_at(n);
      };
      s.to = neighbour(dir, &s.shift);
      s.from = neighbour(-dir, nullptr);
      std::vector<double> out;
      if (s.to >= 0)
        for (std::size_t q = 0; q < before; ++q) {
          const double v = (*pos[k])[q];
          if (dir < 0 ? v < lo + reach : v >= hi - reach) {
            s.send.push_back(static_cast<std::uint32_t>(q));
            const std::size_t at = out.size();
            p.pack(q, out);
            for (int a = 0; a < 3; ++a) out[at + static_cast<std::size_t>(a)] += s.shift[a];
          }
        }
      std::vector<double> in;
      comm_.exchange(s.to, out, s.from, in);
      s.first = p.total();
      s.count = in.size() / record;
      for (std::size_t q = 0; q < s.count; ++q) p.add_remote_ghost(in.data() + q * record, {0, 0, 0});
      swaps_.push_back(std::move(s));
    }
  }
}

void Decomposition::update_ghosts(ParticleArrays& p) const {
  refresh({&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz}, true);
}

void Decomposition::update_ghosts(const std::vector<std::vector<double>*>& arrays) const { refresh(arrays, false); }

// Each swap's sent values, in the build's order (positions shifted across a periodic edge when
// `positions_first`: the first three arrays); the sizes are the build's, one message each way.
void Decomposition::refresh(const std::vector<std::vector<double>*>& arrays, bool positions_first) const {
  const std::size_t m = arrays.size();
  for (const Swap& s : swaps_) {
    out_.resize(m * s.send.size());
    for (std::size_t q = 0; q < s.send.size(); ++q)
      for (std::size_t a = 0; a < m; ++a)
        out_[m * q + a] = (*arrays[a])[s.send[q]] + (positions_first && a < 3 ? s.shift[a] : 0.0);
    in_.resize(m * s.count);
    comm_.exchange_sized(s.to, out_, s.from, in_);
    for (std::size_t q = 0; q < s.count; ++q)
      for (std::size_t a = 0; a < m; ++a) (*arrays[a])[s.first + q] = in_[m * q + a];
  }
}

void Decomposition::fold_ghost_forces(ParticleArrays& p) const {
  std::vector<double>* f[6] = {&p.fx, &p.fy, &p.fz, &p.tx, &p.ty, &p.tz};
  for (auto s = swaps_.rbegin(); s != swaps_.rend(); ++s) {
    out_.resize(6 * s->count);
    for (std::size_t q = 0; q < s->count; ++q)
      for (std::size_t a = 0; a < 6; ++a) out_[6 * q + a] = (*f[a])[s->first + q];
    in_.resize(6 * s->send.size());
    comm_.exchange_sized(s->from, out_, s->to, in_);  // back the way the ghosts came
    for (std::size_t q = 0; q < s->send.size(); ++q)
      for (std::size_t a = 0; a < 6; ++a) (*f[a])[s->send[q]] += in_[6 * q + a];
  }
}

}  // namespace quicksand::parallel
