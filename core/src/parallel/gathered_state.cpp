#include "quicksand/parallel/gathered_state.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <tuple>

namespace quicksand::parallel {

namespace {
double bits(std::uint64_t v) { return std::bit_cast<double>(v); }
std::uint64_t tag_of(double d) { return std::bit_cast<std::uint64_t>(d); }

// Per pair: tag i, tag j, j's position as this rank sees it (3), history (h), |F_n|, |F_t|, F_t (3), sliding.
std::size_t pair_record(std::size_t h) { return 2 + 3 + h + 2 + 3 + 1; }
// Per wall pair: tag, wall, history (h), |F_n|, |F_t|, F_t (3), sliding.
std::size_t wall_record(std::size_t h) { return 2 + h + 2 + 3 + 1; }

// This rank's share: locals, reference positions, pairs, wall pairs, as doubles.
std::vector<double> pack_share(const SimulationState& s, const dem::NeighbourList* lists) {
  const auto& p = s.particles;
  std::vector<double> out;
  out.push_back(static_cast<double>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) p.pack(i, out);
  if (!lists) {
    out.push_back(0), out.push_back(0), out.push_back(0);
    return out;
  }
  const auto ref = lists->reference_positions();
  out.push_back(static_cast<double>(ref[0]->size()));
  for (std::size_t i = 0; i < ref[0]->size(); ++i)
    for (int k = 0; k < 3; ++k) out.push_back((*ref[k])[i]);
  const dem::PairList& pairs = *s.pairs;
  const std::size_t h = pairs.stride;
  out.push_back(static_cast<double>(pairs.size()));
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::uint32_t i = pairs.i[k], j = pairs.j[k];
    out.push_back(bits(p.tag[i])), out.push_back(bits(p.tag[j]));
    out.push_back(p.x[j]), out.push_back(p.y[j]), out.push_back(p.z[j]);
    out.insert(out.end(), pairs.history.begin() + static_cast<std::ptrdiff_t>(k * h),
               pairs.history.begin() + static_cast<std::ptrdiff_t>((k + 1) * h));
    out.push_back(pairs.normal_force[k]), out.push_back(pairs.tangential_force[k]);
    for (int c = 0; c < 3; ++c) out.push_back(pairs.tangential_vector[3 * k + static_cast<std::size_t>(c)]);
    out.push_back(pairs.sliding[k]);
  }
  const dem::WallPairList& walls = *s.wall_pairs;
  out.push_back(static_cast<double>(walls.size()));
  for (std::size_t k = 0; k < walls.size(); ++k) {
    out.push_back(bits(p.tag[walls.particle[k]])), out.push_back(walls.wall[k]);
    out.insert(out.end(), walls.history.begin() + static_cast<std::ptrdiff_t>(k * h),
               walls.history.begin() + static_cast<std::ptrdiff_t>((k + 1) * h));
    out.push_back(walls.normal_force[k]), out.push_back(walls.tangential_force[k]);
    for (int c = 0; c < 3; ++c) out.push_back(walls.tangential_vector[3 * k + static_cast<std::size_t>(c)]);
    out.push_back(walls.sliding[k]);
  }
  return out;
}

// Every rank's pairs and wall pairs, each contact once; the second particle of a contact across a
// periodic boundary becomes a ghost with its shift (one per particle and shift).
void add_contacts(GatheredState& g, const std::vector<std::vector<double>>& shares,
                  const std::vector<std::size_t>& after_particles, const std::vector<std::uint64_t>& tags, std::size_t h,
                  const Box& box) {
  ParticleArrays& p = g.state.particles;
  auto index = [&](std::uint64_t tag) {
    return static_cast<std::uint32_t>(std::lower_bound(tags.begin(), tags.end(), tag) - tags.begin());
  };
  g.pairs.stride = g.walls.stride = h;
  std::map<std::tuple<std::uint32_t, double, double, double>, std::uint32_t> ghosts;
  for (std::size_t r = 0; r < shares.size(); ++r) {
    const auto& m = shares[r];
    std::size_t at = after_particles[r];
    const auto n = static_cast<std::size_t>(m[at++]);
    for (std::size_t q = 0; q < n; ++q, at += pair_record(h)) {
      const double* rec = m.data() + at;
      const std::uint32_t i = index(tag_of(rec[0])), owner = index(tag_of(rec[1]));
      std::array<double, 3> shift{};
      const double seen[3] = {rec[2], rec[3], rec[4]};
      const double true_position[3] = {p.x[owner], p.y[owner], p.z[owner]};
      for (int k = 0; k < 3; ++k)
        if (box.periodic[k])
          shift[k] = std::round((seen[k] - true_position[k]) / box.length(k)) * box.length(k);
      std::uint32_t j = owner;
      if (shift != std::array<double, 3>{0, 0, 0}) {
        const auto key = std::make_tuple(owner, shift[0], shift[1], shift[2]);
        auto it = ghosts.find(key);
        if (it == ghosts.end()) {
          it = ghosts.emplace(key, static_cast<std::uint32_t>(p.total())).first;
          p.add_ghost(owner, shift);
        }
        j = it->second;
      }
      g.pairs.i.push_back(i), g.pairs.j.push_back(j);
      g.pairs.history.insert(g.pairs.history.end(), rec + 5, rec + 5 + h);
      g.pairs.normal_force.push_back(rec[5 + h]), g.pairs.tangential_force.push_back(rec[6 + h]);
      g.pairs.tangential_vector.insert(g.pairs.tangential_vector.end(), rec + 7 + h, rec + 10 + h);
      g.pairs.sliding.push_back(static_cast<std::uint32_t>(rec[10 + h]));
    }
    const auto nw = static_cast<std::size_t>(m[at++]);
    for (std::size_t q = 0; q < nw; ++q, at += wall_record(h)) {
      const double* rec = m.data() + at;
      g.walls.particle.push_back(index(tag_of(rec[0]))), g.walls.wall.push_back(static_cast<std::uint32_t>(rec[1]));
      g.walls.history.insert(g.walls.history.end(), rec + 2, rec + 2 + h);
      g.walls.normal_force.push_back(rec[2 + h]), g.walls.tangential_force.push_back(rec[3 + h]);
      g.walls.tangential_vector.insert(g.walls.tangential_vector.end(), rec + 4 + h, rec + 7 + h);
      g.walls.sliding.push_back(static_cast<std::uint32_t>(rec[7 + h]));
    }
  }
}

std::vector<double> as_doubles(const std::string& bytes) {
  std::vector<double> v(bytes.size() / sizeof(double));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(double));
  return v;
}
}  // namespace

std::unique_ptr<GatheredState> gather_state(const SimulationState& s, const dem::NeighbourList* lists,
                                            std::uint64_t generation) {
  const std::vector<double> share = pack_share(s, lists);
  std::string bytes(reinterpret_cast<const char*>(share.data()), share.size() * sizeof(double));
  const std::vector<std::string> all = s.comm.gather(bytes);
  if (!s.comm.is_root()) return nullptr;

  auto g = std::make_unique<GatheredState>();
  g->state.materials = s.materials, g->state.domain = s.domain, g->state.plates = s.plates;
  g->state.gravity = s.gravity, g->state.step = s.step, g->state.fluid = s.fluid;
  ParticleArrays& p = g->state.particles;
  p = s.particles;  // its next tag; the particles follow
  p.keep_locals(std::vector<std::uint8_t>(p.size(), 0));
  const std::size_t record = ParticleArrays::record_size(), h = s.pairs ? s.pairs->stride : 0;
  std::vector<std::vector<double>> shares;
  for (const auto& b : all) shares.push_back(as_doubles(b));

  // Every particle and its reference position, in tag order.
  struct Particle { std::uint64_t tag; const double* record; std::array<double, 3> ref; };
  std::vector<Particle> particles;
  std::vector<std::size_t> after_particles(shares.size());
  for (std::size_t r = 0; r < shares.size(); ++r) {
    const auto& m = shares[r];
    const auto n = static_cast<std::size_t>(m[0]);
    const std::size_t refs_at = 1 + n * record;
    const auto refs = static_cast<std::size_t>(m[refs_at]);
    for (std::size_t q = 0; q < n; ++q) {
      const double* rec = m.data() + 1 + q * record;
      std::array<double, 3> ref{rec[0], rec[1], rec[2]};
      if (q < refs) ref = {m[refs_at + 1 + 3 * q], m[refs_at + 2 + 3 * q], m[refs_at + 3 + 3 * q]};
      particles.push_back({tag_of(rec[ParticleArrays::record_tag]), rec, ref});
    }
    after_particles[r] = refs_at + 1 + 3 * refs;
  }
  std::sort(particles.begin(), particles.end(), [](const Particle& a, const Particle& b) { return a.tag < b.tag; });
  std::vector<std::uint64_t> tags;
  for (const auto& q : particles) {
    p.append_local(q.record);
    g->x0.push_back(q.ref[0]), g->y0.push_back(q.ref[1]), g->z0.push_back(q.ref[2]);
    tags.push_back(q.tag);
  }
  if (!lists) return g;

  add_contacts(*g, shares, after_particles, tags, h, s.domain.box);
  p.update_ghosts();
  g->pairs.generation = generation;
  g->state.pairs = &g->pairs;
  g->state.wall_pairs = &g->walls;
  return g;
}

}  // namespace quicksand::parallel
