#pragma once
#include <memory>
#include <vector>

#include "quicksand/dem/neighbour_list.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand::parallel {

/// A decomposed run's whole state on rank 0, as a serial run holds it: every particle (sorted
/// by tag), the ghosts its contacts need (periodic images, with owner and shift), every contact
/// once with its history and forces, the reference positions of the last build. What probes,
/// writers and checkpoints read. `state.comm` is a single process: a probe that sums over
/// ranks sums nothing twice.
struct GatheredState {
  SimulationState state;
  dem::PairList pairs;
  dem::WallPairList walls;
  std::vector<double> x0, y0, z0;
  /// The lists as a checkpoint writes them (builds and wall points from `lists`).
  dem::ListsView lists(const dem::NeighbourList& from) const {
    return {pairs, walls, x0, y0, z0, from.wall_reference(), from.builds()};
  }
};

/// Gathers `state` (this rank's share) and `lists` (null: no contact lists) on rank 0, its pair
/// list numbered `generation` (a new number for each gather: the pairs' order is new). Collective;
/// returns null on the other ranks.
std::unique_ptr<GatheredState> gather_state(const SimulationState& state, const dem::NeighbourList* lists,
                                            std::uint64_t generation);

}  // namespace quicksand::parallel
