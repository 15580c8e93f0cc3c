#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "quicksand/parallel/communicator.hpp"
#include "quicksand/state/domain.hpp"
#include "quicksand/state/particle_arrays.hpp"

namespace quicksand::parallel {

/// Contact history keyed by particle tags: entry e belongs to the pair (a[e], b[e]) (a < b), or
/// to particle a[e] and wall (b[e] without its top bit) when b[e]'s top bit is set. Its
/// `stride` values are oriented from a to b (docs/architecture.md, "Decomposition"). It travels
/// with particle a[e].
struct KeyedHistory {
  std::vector<std::uint64_t> a, b;
  std::vector<double> values;
  std::size_t stride = 0;
  std::size_t size() const { return a.size(); }
  void clear() { a.clear(), b.clear(), values.clear(); }
};

/// Bricks per axis for `ranks` ranks: the box's x-y area split into the most nearly square
/// bricks (the least ghost surface), z split too when `split_z` (then in proportion to the
/// box's z extent as well, or `height` m where the box's z is open). Stateless.
std::array<int, 3> choose_bricks(int ranks, const Box& box, bool split_z, double height);

/// Cut positions along one axis that give each of `bricks` slabs an equal share of the
/// `values` (each rank's positions; summed over the ranks by `comm`), within [lower, upper),
/// no slab narrower than `narrowest` m (when the extent allows it). Returns bricks + 1 cuts,
/// the first `lower` and the last `upper`. Collective.
std::vector<double> balanced_cuts(const Communicator& comm, const std::vector<double>& values, int bricks,
                                  double lower, double upper, double narrowest);

/// The box split into bricks, one per rank, each rank owning the particles whose centres lie
/// in its brick, with ghosts of its neighbours' particles within the interaction distance.
/// Periodic axes wrap through the exchange (a single brick along a periodic axis exchanges with
/// itself: the serial code's periodic images). Load balance: cut planes shifted to equal particle
/// counts (balance()), checked at every rebuild.
class Decomposition {
 public:
  /// `bricks` per axis (their product is comm.size()); cuts start uniform over the box
  /// (along an open axis, over [lower, upper) of `open_extent`).
  Decomposition(const Communicator& comm, const Box& box, std::array<int, 3> bricks,
                std::array<double, 2> open_extent, double imbalance_threshold);

  const Communicator& comm() const { return comm_; }
  const std::array<int, 3>& bricks() const { return bricks_; }
  /// The cut positions along axis k (bricks[k] + 1 values; open ends are +-infinity), m.
  const std::vector<double>& cuts(int k) const { return cuts_[k]; }
  /// The rank whose brick holds the point (after wrapping into the box), m.
  int owner_of(double x, double y, double z) const;

  /// Moves the cuts so that every brick holds about the same number of particles. Collective.
  void balance(const ParticleArrays& p, double narrowest);
  /// The largest brick's count over the mean (1: balanced). Collective.
  double imbalance(const ParticleArrays& p) const;
  double imbalance_threshold() const { return threshold_; }

  /// Sends every local particle (wrapped into the box) to the rank that owns its position, with
  /// the history entries it carries; keeps the received ones. Drops ghosts. Collective.
  void migrate(ParticleArrays& p, KeyedHistory& history) const;
  /// Keeps only the particles (and their history entries) this rank owns: a start where every
  /// rank holds all of them. Drops ghosts. Not collective.
  void keep_own(ParticleArrays& p, KeyedHistory& history) const;

  /// Makes the ghosts: every particle within `reach` (m) of a brick face, sent across it, axis by
  /// axis (ghosts of the earlier axes included: edges and corners). Throws std::invalid_argument
  /// when a brick is thinner than `reach` or a periodic length under twice it. Collective.
  void make_ghosts(ParticleArrays& p, double reach);
  /// Refreshes every ghost's position and velocities from its owner. Collective.
  void update_ghosts(ParticleArrays& p) const;
  /// Refreshes the ghosts' values of per-particle arrays (locals and ghosts). Collective.
  void update_ghosts(const std::vector<std::vector<double>*>& arrays) const;
  /// Adds every ghost's force and torque to its owner's (in the reverse order of the exchange),
  /// Collective.
  void fold_ghost_forces(ParticleArrays& p) const;

 private:
  struct Swap {
    int to = -1, from = -1;             // neighbour ranks (-1: none, an open end)
    std::vector<std::uint32_t> send;    // particles (locals or earlier ghosts) sent
    std::array<double, 3> shift{};      // added to the positions sent, m (a periodic wrap)
    std::size_t first = 0, count = 0;   // the ghosts received
  };
  void refresh(const std::vector<std::vector<double>*>& arrays, bool positions_first) const;
  std::array<int, 3> coordinates(int rank) const;
  int rank_at(std::array<int, 3> c) const;
  int brick_along(int k, double v) const;
  double wrapped(int k, double v) const;

  Communicator comm_;
  Box box_;
  std::array<int, 3> bricks_;
  std::array<int, 3> me_{};
  std::array<std::vector<double>, 3> cuts_;
  double threshold_;
  std::vector<Swap> swaps_;
  // Scratch of the per-substep exchanges, kept so that a substep allocates nothing.
  mutable std::vector<double> out_, in_;
};

}  // namespace quicksand::parallel
