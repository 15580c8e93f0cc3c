#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "quicksand/fluid/fluid_grid.hpp"
#include "quicksand/state/rigid_plate.hpp"

namespace quicksand {

/// The simulation box, m. Along a periodic axis a particle leaving at `upper` re-enters at
/// `lower`; along the others the box confines nothing (walls do) and gives only the default
/// plate area (its x-y footprint).
struct Box {
  std::array<double, 3> lower = {0, 0, 0};
  std::array<double, 3> upper = {0, 0, 0};
  std::array<bool, 3> periodic = {false, false, false};
  /// Edge length along axis `k`, m.
  double length(int k) const { return upper[k] - lower[k]; }
};

/// An infinite plane that particles on its `normal` side touch. Moves at `velocity` (m/s).
struct Wall {
  std::array<double, 3> point = {0, 0, 0};     ///< a point of the plane, m
  std::array<double, 3> normal = {0, 0, 1};    ///< unit normal, into the particles' side
  std::array<double, 3> velocity = {0, 0, 0};  ///< m/s
  std::int32_t material = 0;                   ///< index into the material table
};

/// A plate to form from the particles whose centres lie in a box, once they are inserted.
struct PlateSpec {
  RigidPlate plate;                    ///< its motion; mass 0 means the members' sum
  std::array<double, 3> lower, upper;  ///< m
};

/// The box, the walls and the plates of a case.
struct Domain {
  Box box;
  std::vector<Wall> walls;
  /// Per wall, 1 where the case makes it rigid (infinitely stiff: a contact's E* and G* come from
  /// the particle alone), else 0. From the case, not the checkpoint (Wall's layout is saved raw).
  std::vector<std::uint8_t> rigid_walls;
  std::vector<PlateSpec> plates;
  std::optional<GridSpec> grid;  ///< the fluid grid, when the case sets /grid
};

}  // namespace quicksand
