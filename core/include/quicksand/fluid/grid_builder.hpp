#pragma once
#include <array>
#include <string>
#include <vector>

#include "quicksand/fluid/fluid_grid.hpp"
#include "quicksand/state/simulation_state.hpp"

namespace quicksand {

/// The grid of `spec` over `state`'s box (x and y must be periodic) between the bounds: a
/// plate's inner surface is the highest member's top (bottom plate) or the lowest member's
/// bottom (top plate). Throws ParameterError (pointing into /grid) for an unknown plate, a
/// non-periodic x or y, or bounds that leave no height.
/// The grid's layout is in its `layout`.
FluidGrid make_fluid_grid(const GridSpec& spec, const SimulationState& state);

/// The most cells a fluid grid may have (about 14 GB of the core's cell fields alone; every
/// cell index then fits a 32-bit integer).
inline constexpr double max_grid_cells = 1e8;

/// The cells of a domain of lengths {lx, ly, height} (m) for the targets in `spec`: per axis the
/// whole number of cells nearest to length / target (at least 1), and the edges that gives.
/// Throws ParameterError at /grid/cell_size for a non-finite count or more than max_grid_cells.
GridLayout grid_layout(const GridSpec& spec, const std::array<double, 3>& lengths);

/// One line per axis whose requested cell edge was rounded to fit (empty when none was), for
/// the run log: "/grid/cell_size: z edge 0.0015 m does not divide the layer's 0.02 m: ...".
std::vector<std::string> grid_rounding_warnings(const GridLayout& layout);

/// The built grid in a line: "fluid grid: 4 x 4 x 13 cells of 0.001 x 0.001 x 0.00153846 m".
std::string describe_grid(const GridLayout& layout);

/// Moves the bounds with their plates (rigid translation) and sets the mesh velocities.
void follow_plates(FluidGrid& grid, const std::vector<RigidPlate>& plates);

}  // namespace quicksand
