#pragma once
#include "quicksand/fluid/fluid_grid.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// The grid of `spec` over `state`'s box (x and y must be periodic) between the bounds: a
/// plate's inner surface is the highest member's top (bottom plate) or the lowest member's
/// bottom (top plate). Throws ParameterError (pointing into /grid) for an unknown plate, a
/// non-periodic x or y, or bounds that leave no height.
FluidGrid make_fluid_grid(const GridSpec& spec, const SimulationState& state);

/// Moves the bounds with their plates (rigid translation) and sets the mesh velocities.
void follow_plates(FluidGrid& grid, const std::vector<RigidPlate>& plates);

}  // namespace quicksand
