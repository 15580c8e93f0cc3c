#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "contact_loop.hpp"
#include "quicksand/parallel/threads.hpp"

namespace quicksand::contact {

// The threaded force pass (docs/parallel.md). A pair's force cannot be added to its particles
// by whichever thread evaluates it: two threads would write one particle, and the order of the
// additions, hence the last bits of the sums, would depend on the schedule. Instead each thread
// owns a range of particles and the pairs whose i is among them, and evaluates those in list
// order: a particle only its thread touches (interior) gets each force at once; for the others
// the pairs store their shares (PairShare), which each such particle adds itself, in the order of
// the pair list. Either way that is the order the serial pass adds them in, so starting from the
// same value and adding the same numbers gives the same bits, for any number of threads.

/// Lists, for every particle (locals and ghosts, `particles` of them), its candidate pairs in
/// the order of `pairs`: entry 2k for pair k where it is i, 2k + 1 where it is j. Rebuilt only
/// when the list changed (PairList::generation); returns whether it was.
template <class C>
bool index_pairs_by_particle(const dem::PairList& pairs, std::size_t particles, ContactScratch<C>& s) {
  if (s.entries_generation == pairs.generation && s.entries_particles == particles &&
      s.entries.size() == 2 * pairs.size())
    return false;
  const std::size_t n = pairs.size();
  s.first_entry.assign(particles + 1, 0);
  for (std::size_t k = 0; k < n; ++k) ++s.first_entry[pairs.i[k] + 1], ++s.first_entry[pairs.j[k] + 1];
  for (std::size_t q = 0; q < particles; ++q) s.first_entry[q + 1] += s.first_entry[q];
  std::vector<std::uint32_t> next(s.first_entry.begin(), s.first_entry.end() - 1);
  s.entries.resize(2 * n);
  for (std::size_t k = 0; k < n; ++k) {
    s.entries[next[pairs.i[k]]++] = static_cast<std::uint32_t>(2 * k);
    s.entries[next[pairs.j[k]]++] = static_cast<std::uint32_t>(2 * k + 1);
  }
  s.entries_generation = pairs.generation;
  s.entries_particles = particles;
  return true;
}

/// Splits the pairs by the owner of i when the list allows it (ordered by i, every i local, as
/// the neighbour build makes it): thread t owns the locals of parallel::my_share() and the pairs
/// whose i it owns. A particle is interior when every partner is owned by its thread or is a
/// ghost; then only that thread ever adds to it, in the pairs' order, so it can add each force
/// as it is evaluated. The others (and every ghost) take the stored shares. Recomputed with the
/// pair index or when the thread count changes.
template <class C>
void split_by_owner(const dem::PairList& pairs, std::size_t locals, std::size_t particles, std::size_t threads,
                    ContactScratch<C>& s, bool index_rebuilt) {
  if (!index_rebuilt && s.owner_threads == threads) return;
  s.owner_threads = threads;
  const std::size_t n = pairs.size();
  s.by_owner = true;
  for (std::size_t k = 0; k < n && s.by_owner; ++k)
    s.by_owner = pairs.i[k] < locals && (k == 0 || pairs.i[k - 1] <= pairs.i[k]);
  if (!s.by_owner) return;
  std::vector<std::uint32_t> owner(locals);
  for (std::size_t t = 0; t < threads; ++t)
    for (std::size_t q = locals * t / threads; q < locals * (t + 1) / threads; ++q) owner[q] = static_cast<std::uint32_t>(t);
  s.interior.assign(particles, 0);
  std::fill(s.interior.begin(), s.interior.begin() + static_cast<std::ptrdiff_t>(locals), 1);
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = pairs.i[k], j = pairs.j[k];
    if (j < locals && owner[i] != owner[j]) s.interior[i] = s.interior[j] = 0;
  }
  s.boundary.clear();
  for (std::size_t q = 0; q < particles; ++q)
    if (!s.interior[q]) s.boundary.push_back(static_cast<std::uint32_t>(q));
  s.first_pair.assign(threads + 1, n);
  for (std::size_t t = 0, k = 0; t < threads; ++t) {
    const std::size_t lo = locals * t / threads;
    while (k < n && pairs.i[k] < lo) ++k;
    s.first_pair[t] = k;
  }
}

/// Screening by the calling thread of its share [first, last) of the candidate pairs, in two
/// steps with a barrier between. screen_share() is screen_pairs() on the share: it lists the
/// share's touching pairs at the front of its part of `s.listed`, the others at the back, resets
/// the history and forces of the others, and returns how many touch. place_share() then gives
/// every touching pair its index in the whole touching list (`offset`: the touching pairs of
/// the lower shares), and every other pair the index of the zero share (no_share()).
template <class C>
std::size_t screen_share(const ParticleArrays& p, dem::PairList& pairs, ContactScratch<C>& s, std::size_t first,
                         std::size_t last) {
  return screen_range(p, pairs, s.listed.data() + first, first, last);
}

template <class C>
void place_share(ContactScratch<C>& s, std::size_t first, std::size_t last, std::size_t count, std::size_t offset,
                 std::uint32_t no_share) {
  const std::uint32_t* __restrict listed = s.listed.data() + first;
  std::uint32_t* __restrict slot = s.slot.data();
  std::uint32_t* __restrict touching = s.touching.data() + offset;
  for (std::size_t c = 0; c < count; ++c) {
    touching[c] = listed[c];
    slot[listed[c]] = static_cast<std::uint32_t>(offset + c);
  }
  for (std::size_t c = count; c < last - first; ++c) slot[listed[c]] = no_share;
}

/// Evaluates touching pairs [first, first + count) of `s.touching` (count <= lanes, all owned by
/// the calling thread) in `b`: adds each force to an interior end at once and stores the share
/// only where an end is not interior.
template <class C, class Kernel>
void evaluate_owned(ContactView& view, const PairTable<C>& table, Rolling rolling, const DashpotVelocities& d,
                    ContactScratch<C>& s, PairBlock<C>& b, std::size_t first, std::size_t count, Kernel& kernel) {
  auto& p = view.particles;
  auto& pairs = view.pairs;
  const std::uint8_t* interior = s.interior.data();
  auto apply = [&](std::size_t l, std::size_t t) {
    const std::size_t k = s.touching[t], i = pairs.i[k], j = pairs.j[k];
    const PairShare share = store_lane(b, l, pairs, k, rolling);
    if (interior[i]) {
      p.fx[i] += share.force[0], p.fy[i] += share.force[1], p.fz[i] += share.force[2];
      p.tx[i] += share.torque_i[0], p.ty[i] += share.torque_i[1], p.tz[i] += share.torque_i[2];
    }
    if (interior[j]) {
      p.fx[j] -= share.force[0], p.fy[j] -= share.force[1], p.fz[j] -= share.force[2];
      p.tx[j] += share.torque_j[0], p.ty[j] += share.torque_j[1], p.tz[j] += share.torque_j[2];
    }
    if (!(interior[i] & interior[j])) s.shares[t] = signed_share(share);
  };
  if (!use_avx2_path()) {
    for (std::size_t t = first; t < first + count; ++t) {
      gather_lane(b, 0, p, d, pairs, table, s.touching[t]);
      evaluate_lane(b, 0, view.dt, *b.coefficients[0], kernel);
      apply(0, t);
    }
    return;
  }
  for (std::size_t l = 0; l < count; ++l) gather_lane(b, l, p, d, pairs, table, s.touching[first + l]);
  evaluate_gathered(b, count, view.dt, kernel);
  for (std::size_t l = 0; l < count; ++l) apply(l, first + l);
}

/// Adds to particles [first, last) the shares of their candidate pairs, in the pairs' order:
/// without a branch, a pair that does not touch adding the zero share (a sum of contact forces
/// starts at +0 and so never is -0, the one value that adding +0 changes).
template <class C>
void add_shares(ParticleArrays& p, const ContactScratch<C>& s, std::size_t first, std::size_t last) {
  const std::uint32_t* __restrict entries = s.entries.data();
  const std::uint32_t* __restrict slot = s.slot.data();
  const SignedShare* __restrict shares = s.shares.data();
  for (std::size_t q = first; q < last; ++q) {
    double f[3] = {p.fx[q], p.fy[q], p.fz[q]}, t[3] = {p.tx[q], p.ty[q], p.tz[q]};
    for (std::uint32_t e = s.first_entry[q]; e < s.first_entry[q + 1]; ++e) {
      const double* share = shares[slot[entries[e] >> 1]].of[entries[e] & 1u];
      f[0] += share[0], f[1] += share[1], f[2] += share[2];
      t[0] += share[3], t[1] += share[4], t[2] += share[5];
    }
    p.fx[q] = f[0], p.fy[q] = f[1], p.fz[q] = f[2];
    p.tx[q] = t[0], p.ty[q] = t[1], p.tz[q] = t[2];
  }
}

/// add_shares() for the particles boundary[first, last).
template <class C>
void add_boundary_shares(ParticleArrays& p, const ContactScratch<C>& s, std::size_t first, std::size_t last) {
  for (std::size_t b = first; b < last; ++b) add_shares(p, s, s.boundary[b], s.boundary[b] + 1);
}

/// The pairs' part of add_contact_forces() on the threads of parallel::threads_in_use(),
/// bitwise what add_pair_forces_serial() gives. Split by owner (split_by_owner()): each thread
/// screens and evaluates its own pairs in order, adding forces to its interior particles at
/// once; after a barrier the other particles sum their stored shares. A list not ordered by i
/// (the neighbour build never makes one) runs the serial pass instead.
template <class C, class Kernel>
void add_pair_forces_threaded(ContactView& view, const PairTable<C>& table, Rolling rolling, ContactScratch<C>& s,
                              Kernel& kernel) {
  auto& p = view.particles;
  auto& pairs = view.pairs;
  const std::size_t n = pairs.size(), threads = parallel::threads_in_use();
  const bool rebuilt = index_pairs_by_particle(pairs, p.total(), s);
  split_by_owner(pairs, p.size(), p.total(), threads, s, rebuilt);
  if (!s.by_owner) return add_pair_forces_serial(view, table, rolling, s, kernel);
  const auto no_share = static_cast<std::uint32_t>(n);  // shares[n] stays zero
  if (s.slot.size() < n) s.slot.resize(n);
  if (s.touching.size() < n) s.touching.resize(n);
  if (s.listed.size() < n) s.listed.resize(n);
  if (s.shares.size() < n + 1) s.shares.resize(n + 1);
  s.shares[n] = SignedShare{};
  if (s.blocks.size() < threads) s.blocks.resize(threads);
  s.counted.assign(threads, 0);
  const DashpotVelocities d = dashpot_velocities(view);
  constexpr std::size_t lanes = PairBlock<C>::lanes;
#pragma omp parallel num_threads(threads)
  {
    // Range r (of `threads`) is handled by thread r mod team: the team may be smaller than asked
    // for (OMP_THREAD_LIMIT), and one thread handling several whole ranges keeps every interior
    // particle to one thread.
    const std::size_t me = parallel::my_thread(), team = parallel::team_size();
    for (std::size_t r = me; r < threads; r += team)
      s.counted[r] = screen_share(p, pairs, s, s.first_pair[r], s.first_pair[r + 1]);
#pragma omp barrier
    for (std::size_t r = me; r < threads; r += team) {
      std::size_t offset = 0;
      for (std::size_t t = 0; t < r; ++t) offset += s.counted[t];
      const std::size_t count = s.counted[r];
      place_share(s, s.first_pair[r], s.first_pair[r + 1], count, offset, no_share);
      for (std::size_t from = offset; from < offset + count; from += lanes)  // only this thread reads them
        evaluate_owned(view, table, rolling, d, s, s.blocks[me], from, std::min(lanes, offset + count - from), kernel);
    }
#pragma omp barrier
    const auto [lo, hi] = parallel::my_share(s.boundary.size());
    add_boundary_shares(p, s, lo, hi);
  }
}

/// The particle-wall contacts of add_contact_forces(). The list holds each wall's contacts
/// together, a particle at most once per wall (the neighbour list's build), so each wall's run
/// is split among the threads and the runs follow each other: every particle adds its walls'
/// forces in list order, as the serial loop does.
template <class C, class Kernel>
void add_wall_forces(ContactView& view, const PairTable<C>& table, Rolling rolling, bool threaded, Kernel& kernel) {
  auto& walls = view.wall_pairs;
  const DashpotVelocities d = dashpot_velocities(view);
  const std::size_t n = walls.size();
  for (std::size_t first = 0; first < n;) {
    std::size_t last = first + 1;
    while (last < n && walls.wall[last] == walls.wall[first]) ++last;
#pragma omp parallel for schedule(static) if (threaded && last - first >= parallel::threshold())
    for (std::size_t k = first; k < last; ++k) add_wall_contact(view, table, rolling, d, k, kernel);
    first = last;
  }
}

}  // namespace quicksand::contact
