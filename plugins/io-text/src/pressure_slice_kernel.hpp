#pragma once
#include <vector>

#include "quicksand/fluid/fluid_grid.hpp"

namespace quicksand::io {

/// Which x-z section of the fluid grid a pressure slice takes.
enum class SliceKind {
  mean,    ///< the mean over the ny cells of each (ix, iz) column along y
  middle,  ///< the cells at mid-y: the middle cell for odd ny, the mean of the two middle cells for even ny
};

/// The excess pore pressure on an x-z section of `g`, Pa: nx * nz values, ix fastest
/// (value ix + nx iz), for the reference paper's pore-pressure maps (Figs. 2-3).
inline std::vector<double> pressure_slice(const FluidGrid& g, SliceKind kind) {
  const auto [nx, ny, nz] = g.cells;
  std::vector<double> out(nx * nz, 0.0);
  const std::size_t first = kind == SliceKind::mean ? 0 : (ny - 1) / 2;
  const std::size_t last = kind == SliceKind::mean ? ny - 1 : ny / 2;  // inclusive
  const double weight = 1.0 / static_cast<double>(last - first + 1);
  for (std::size_t iz = 0; iz < nz; ++iz)
    for (std::size_t iy = first; iy <= last; ++iy)
      for (std::size_t ix = 0; ix < nx; ++ix) out[ix + nx * iz] += weight * g.pressure[g.index(ix, iy, iz)];
  return out;
}

}  // namespace quicksand::io
