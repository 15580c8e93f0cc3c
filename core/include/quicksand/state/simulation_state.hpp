#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "quicksand/dem/neighbour_list.hpp"
#include "quicksand/fluid/fluid_grid.hpp"
#include "quicksand/parallel/communicator.hpp"
#include "quicksand/state/domain.hpp"
#include "quicksand/state/material_table.hpp"
#include "quicksand/state/particle_arrays.hpp"
#include "quicksand/state/rigid_plate.hpp"

namespace quicksand {

/// Where the run is in time.
struct StepInfo {
  double time = 0;              ///< simulated time at the end of the step, s
  double dem_dt = 0;            ///< DEM substep, s
  double fluid_dt = 0;          ///< fluid step, s
  std::uint64_t dem_step = 0;   ///< DEM substeps completed
  std::uint64_t fluid_step = 0; ///< fluid steps completed
};

/// Everything the plugins act on. Owned by the coupled loop; plugins receive it by reference.
struct SimulationState {
  ParticleArrays particles;
  MaterialTable materials;
  Domain domain;
  std::vector<RigidPlate> plates;  ///< indexed by ParticleArrays::body
  std::array<double, 3> gravity = {0.0, 0.0, -9.81};  ///< m/s^2, z up
  StepInfo step;
  FluidGrid fluid;  ///< the pore-fluid grid and its fields (inactive in a dry run)
  /// The candidate contacts of the current neighbour list, with the forces of the last force
  /// evaluation (null when the contact model needs no pairs). Set by the loop; read by probes.
  const dem::PairList* pairs = nullptr;
  const dem::WallPairList* wall_pairs = nullptr;
  /// The ranks the run is split over (one process unless started by mpirun or srun). `particles`
  /// and `pairs` are then this rank's share (its brick's particles and their ghosts); plates,
  /// walls and the fluid grid are the same on every rank. A model that sums over particles or
  /// contacts for a value every rank uses (a plate's load, a cell's solid volume) sums its share
  /// and then over the ranks with `comm.sum` (docs/architecture.md, "Decomposition").
  parallel::Communicator comm;
};

}  // namespace quicksand
