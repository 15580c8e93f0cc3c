// The coupled loop over MPI ranks (docs/architecture.md, "Decomposition"): the split of the box
// into bricks at the start, the agreement of every rank on what the run does next, and the
// whole state gathered on rank 0 for the probes, writers and checkpoints.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <limits>

#include "quicksand/errors.hpp"
#include "quicksand/loop/coupled_loop.hpp"

namespace quicksand {

void CoupledLoop::distribute() {
  const parallel::Communicator& comm = state_.comm;
  if (!comm.distributed() || split_) return;
  if (!neighbours_)
    throw ParameterError({"/contact", "a run over several MPI ranks splits its particles by their contacts' neighbour "
                          "lists, and this contact model keeps none", {"run it as one process"}});
  if (stop_events_.active())
    throw ParameterError({"/run/stop", "the particle events of /run/stop (contacts_ended, particle_speed) are not yet "
                          "watched across MPI ranks", {"run this case as one process"}});
  auto& p = state_.particles;
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (std::size_t i = 0; i < p.size(); ++i) low = std::min(low, p.z[i]), high = std::max(high, p.z[i]);
  std::array<int, 3> bricks = settings_.bricks;
  if (bricks == std::array<int, 3>{0, 0, 0})
    bricks = parallel::choose_bricks(comm.size(), state_.domain.box, settings_.split_z, high - low);
  if (bricks[0] * bricks[1] * bricks[2] != comm.size() || bricks[0] < 1 || bricks[1] < 1 || bricks[2] < 1)
    throw ParameterError({"/run/decomposition/bricks",
                          fmt::format("{} x {} x {} bricks for {} ranks: their product must be the rank count", bricks[0],
                                      bricks[1], bricks[2], comm.size()),
                          {"give bricks whose product is the number of ranks, or [0, 0, 0] to let the run choose"}});
  for (int k = 0; k < 3; ++k)
    if (bricks[k] > 1 && !state_.domain.box.periodic[k] && k < 2)
      throw ParameterError({"/run/decomposition/bricks", fmt::format("the box is not periodic along {}: split it along "
                            "periodic x and y, or along z", "xyz"[k]), {"set bricks to 1 along that axis"}});
  particles_in_run_ = p.size();  // every rank holds every particle until the split
  split_ = std::make_unique<parallel::Decomposition>(comm, state_.domain.box, bricks, std::array<double, 2>{low, high},
                                                     settings_.rebalance_above);
  try {
    neighbours_->distribute(p, state_.domain, *split_);
  } catch (const std::invalid_argument& e) {
    throw ParameterError({"/run/decomposition", e.what(), {"run on fewer ranks, or choose other bricks"}});
  }
  split_->update_ghosts(p);
}

// Members on many ranks: each rank's share of a plate's contact force, summed, one load (and one
// motion) for all.
void CoupledLoop::sum_plate_forces() {
  if (state_.plates.empty()) return;
  auto& f = plate_forces_;  // kept: a substep allocates nothing
  f.clear();
  for (const auto& plate : state_.plates) f.insert(f.end(), plate.contact_force.begin(), plate.contact_force.end());
  state_.comm.sum(f);
  for (std::size_t k = 0; k < state_.plates.size(); ++k)
    std::copy_n(f.begin() + static_cast<std::ptrdiff_t>(3 * k), 3, state_.plates[k].contact_force.begin());
}

std::unique_ptr<parallel::GatheredState> CoupledLoop::gathered() const {
  return parallel::gather_state(state_, neighbours_.get(), ++gathers_);
}

// Each rank's verdict, the first rank's failure (its message) thrown on every rank.
void CoupledLoop::agree_on_failure(const std::string& failure) const {
  if (!split_) {
    if (!failure.empty()) throw RunDiverged(failure);
    return;
  }
  const auto all = state_.comm.gather(failure);
  std::string first;
  for (std::size_t r = 0; r < all.size() && first.empty(); ++r)
    if (!all[r].empty()) first = r == 0 ? all[r] : fmt::format("on rank {}: {}", r, all[r]);
  state_.comm.broadcast(first);
  failure_collective_ = !first.empty();
  if (!first.empty()) throw RunDiverged(first);
}

}  // namespace quicksand
