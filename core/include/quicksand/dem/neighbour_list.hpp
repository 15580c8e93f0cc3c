#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "quicksand/io/binary_stream.hpp"
#include "quicksand/parallel/decomposition.hpp"
#include "quicksand/state/domain.hpp"
#include "quicksand/state/particle_arrays.hpp"

namespace quicksand::dem {

/// Candidate contacts between particles: each pair once (i < j for two local particles; a local
/// particle and a ghost only when the local tag is the smaller), with `stride` doubles of
/// per-contact history each. i is always a local particle, and the list is ordered by i (the
/// threaded contact pass splits it by i's owner thread).
struct PairList {
  std::vector<std::uint32_t> i, j;  ///< indices into ParticleArrays (j may be a ghost)
  std::vector<double> history;      ///< stride doubles per pair
  std::vector<double> normal_force;      ///< |F_n| of the last force evaluation, N (0: not touching)
  std::vector<double> tangential_force;  ///< |F_t| of the last force evaluation, N
  /// F_t on i of the last force evaluation, 3 per pair (x, y, z), N (j receives the opposite)
  std::vector<double> tangential_vector;
  /// 1 when the last force evaluation found the pair sliding: F_n > 0 and |F_t| at the Coulomb
  /// cap, |F_t| >= (1 - 1e-12) mu F_n; else 0
  std::vector<std::uint32_t> sliding;
  std::size_t stride = 0;
  std::uint64_t generation = 0;  ///< changes whenever i and j do (a build, a restore): for caches of pair indices
  std::size_t size() const { return i.size(); }
};

/// Candidate contacts between particles and walls, with history like PairList.
struct WallPairList {
  std::vector<std::uint32_t> particle, wall;
  std::vector<double> history;
  std::vector<double> normal_force, tangential_force;  ///< as in PairList, N
  std::vector<double> tangential_vector;  ///< as in PairList: F_t on the particle, N
  std::vector<std::uint32_t> sliding;     ///< as in PairList
  std::size_t stride = 0;
  std::size_t size() const { return particle.size(); }
};

/// Settings of the neighbour search.
struct NeighbourSettings {
  double skin = 0;                  ///< m, added to the contact distance r_i + r_j
  std::size_t history_size = 0;     ///< doubles of history per contact
  std::size_t reorder_every = 20;   ///< builds between reorderings in cell order (0: never)
};

/// What a checkpoint holds of the neighbour lists (NeighbourList's own, or lists gathered from
/// the ranks of a decomposed run).
struct ListsView {
  const PairList& pairs;
  const WallPairList& walls;
  const std::vector<double>& x0;  ///< each local particle's position at the last build, m
  const std::vector<double>& y0;
  const std::vector<double>& z0;
  const std::vector<std::array<double, 3>>& wall0;  ///< each wall's point at the last build, m
  std::uint64_t builds;
};

/// Linked cells plus Verlet lists with a skin, over local particles and their periodic ghosts.
/// Rebuilt when a particle has moved more than half the skin since the last build; a build wraps
/// local particles into the periodic box, makes the ghosts, and carries every contact's history
/// over (keyed by the two tags, turned to each new pair's orientation), through rebuilds,
/// reorderings and periodic wraps. Over MPI ranks (distribute()) a build also migrates the
/// particles to the ranks owning their bricks and exchanges ghosts with the neighbouring ranks.
class NeighbourList {
 public:
  explicit NeighbourList(NeighbourSettings settings);

  /// True when a particle or a wall has moved more than skin / 2 since the last build (or
  /// when nothing was built yet), and when a particle's displacement is NaN.
  bool needs_rebuild(const ParticleArrays& p, const Domain& domain) const;
  /// Rebuilds the lists for `p` in `domain` (wraps, ghosts, reorders when due). Throws
  /// std::invalid_argument when a periodic length is below twice the interaction distance, and
  /// RunDiverged for a non-finite position, radius or skin, or particles spanning more than the
  /// largest double (so it never loops forever or indexes outside its cells).
  void build(ParticleArrays& p, const Domain& domain);

  PairList& pairs() { return pairs_; }
  WallPairList& wall_pairs() { return wall_pairs_; }
  const PairList& pairs() const { return pairs_; }
  std::uint64_t builds() const { return builds_; }

  /// Writes the lists, their history and forces, and the reference positions (a checkpoint).
  void save(io::BinaryWriter& out) const;
  /// Reads what save() wrote: the next rebuild happens exactly when it would have. The tangential
  /// force vectors and sliding flags are not saved (every force evaluation sets them before
  /// anything reads them): they restart at zero. Throws io::CheckpointError unless the lists are
  /// consistent: equal lengths, the contact model's history stride, particle indices below
  /// `particles` (locals and ghosts), wall indices below `walls`, finite values.
  void restore(io::BinaryReader& in, std::size_t particles, std::size_t walls);
  /// Writes, in save()'s format, only the contacts that carry history or force, with ghosts
  /// replaced by their owners: enough for a later build to carry the history over by tags
  /// (a stage start), not for a bitwise restart.
  void save_contacts(io::BinaryWriter& out, const ParticleArrays& p) const;
  double skin() const { return settings_.skin; }
  /// save()'s format for any lists.
  static void save_lists(io::BinaryWriter& out, const ListsView& lists);
  /// save_contacts()'s format for any lists over particles `p`.
  static void save_contacts_of(io::BinaryWriter& out, const ParticleArrays& p, const ListsView& lists);
  /// The local particles' positions at the last build (x, y, z), m.
  std::array<const std::vector<double>*, 3> reference_positions() const { return {&x0_, &y0_, &z0_}; }
  /// The walls' points at the last build, m.
  const std::vector<std::array<double, 3>>& wall_reference() const { return wall0_; }

  /// The current lists' contact history keyed by tags, oriented from the smaller tag (what a
  /// later build carries over).
  parallel::KeyedHistory keyed_history(const ParticleArrays& p) const;
  /// Splits the run over `split`'s ranks: every rank holds every particle (and these lists);
  /// each keeps the particles of its brick and their contact history and builds. From then on
  /// every build migrates particles, exchanges ghosts with the neighbouring ranks and carries
  /// the history over by tags across ranks. Collective.
  void distribute(ParticleArrays& p, const Domain& domain, parallel::Decomposition& split);
  /// Twice the largest radius (over all ranks) plus the skin: the ghosts' reach, m.
  double interaction_distance(const ParticleArrays& p) const;

 private:
  /// Throws RunDiverged for a non-finite position or radius of a local particle.
  void check_finite(const ParticleArrays& p) const;
  void wrap(ParticleArrays& p, const Box& box) const;
  void make_ghosts(ParticleArrays& p, const Box& box, double reach) const;
  void bin(const ParticleArrays& p, double cell);
  void reorder(ParticleArrays& p);
  void make_pairs(const ParticleArrays& p);
  void list_pairs(const ParticleArrays& p, std::size_t first, std::size_t last, std::vector<std::uint32_t>& out_i,
                  std::vector<std::uint32_t>& out_j) const;
  void pair_walls(const ParticleArrays& p, const Domain& domain);
  void append_keyed(const ParticleArrays& p, parallel::KeyedHistory& keyed) const;
  void carry_history(const ParticleArrays& p, const parallel::KeyedHistory& keyed);
  void clear_sliding_state();  // tangential vectors and sliding flags sized to the lists, zero
  void check_restored(std::size_t particles, std::size_t walls) const;  // after restore()

  NeighbourSettings settings_;
  PairList pairs_;
  WallPairList wall_pairs_;
  parallel::KeyedHistory seeded_;            // history the next build carries besides its own lists'
  parallel::Decomposition* split_ = nullptr;  // the ranks' bricks (null: one process)
  std::vector<double> x0_, y0_, z0_;  // local positions at the last build
  std::vector<std::array<double, 3>> wall0_;  // wall points at the last build
  // Linked cells (scratch): grid origin, cell size, counts, head of each cell, next in cell.
  std::array<double, 3> grid_lower_{};
  double cell_ = 0;
  std::array<std::int64_t, 3> cells_{};
  std::vector<std::uint32_t> cell_head_, cell_next_, cell_of_;
  std::uint64_t builds_ = 0;
};

}  // namespace quicksand::dem
