#pragma once
// Checks of the structure of a state read from a checkpoint, after its checksum: what a crafted
// or damaged file could make inconsistent. Each throws io::CheckpointError naming the part.
#include <cstddef>
#include <vector>

#include "quicksand/loop/coupled_loop.hpp"

namespace quicksand {

/// Step counters and time steps: finite, steps > 0, at least one substep.
void check_restored_steps(const StepInfo& step, const TimeSteps& steps);
/// Every particle's material indexes the table (`materials` entries) and its body a plate
/// (`plates` entries) or is -1.
void check_restored_particles(const ParticleArrays& p, std::size_t materials, std::size_t plates);
/// Finite plate values, a positive mass, axes free or prescribed.
void check_restored_plates(const std::vector<RigidPlate>& plates);
/// Finite wall values and materials in the table.
void check_restored_walls(const std::vector<Wall>& walls, std::size_t materials);
/// The plates carrying the fluid grid's bounds exist.
void check_restored_grid(const FluidGrid& grid, std::size_t plates);

}  // namespace quicksand
