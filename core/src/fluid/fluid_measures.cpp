#include "quicksand/fluid/fluid_measures.hpp"

#include <algorithm>
#include <cmath>

namespace quicksand {

namespace {
std::size_t layer_size(const FluidGrid& g) { return g.cells[0] * g.cells[1]; }

// Mean of face f (0..5 as face_pressures) over the cells of layer iz, Pa.
double layer_face_pressure(const FluidGrid& g, std::size_t iz, int f) {
  double sum = 0;
  for (std::size_t iy = 0; iy < g.cells[1]; ++iy)
    for (std::size_t ix = 0; ix < g.cells[0]; ++ix)
      sum += face_pressures(g, ix, iy, iz)[static_cast<std::size_t>(f)];
  return sum / static_cast<double>(layer_size(g));
}

double layer_mean_pressure(const FluidGrid& g, std::size_t iz) {
  double sum = 0;
  for (std::size_t c = iz * layer_size(g); c < (iz + 1) * layer_size(g); ++c) sum += g.pressure[c];
  return sum / static_cast<double>(layer_size(g));
}

// eps (u_f - u_s) along z of cell c, m/s.
double relative_superficial(const FluidGrid& g, std::size_t c) {
  return g.porosity(c) * (g.fluid_vz[c] - g.solid_vz[c]);
}

// Darcy flux per unit area from cell (ix, iy, iz) through its bottom (f = 4) or top (f = 5)
// face, upward positive, m/s.
double darcy_face_velocity(const FluidGrid& g, std::size_t ix, std::size_t iy, std::size_t iz,
                           int f) {
  const std::size_t c = g.index(ix, iy, iz);
  const double face = face_pressures(g, ix, iy, iz)[static_cast<std::size_t>(f)];
  const double drop = f == 4 ? face - g.pressure[c] : g.pressure[c] - face;
  return g.permeability[c] / g.fluid.viscosity * drop / (0.5 * g.dz());
}
}  // namespace

double base_surface_pressure(const FluidGrid& g) { return g.base_pressure; }

double top_surface_pressure(const FluidGrid& g) {
  return layer_face_pressure(g, g.cells[2] - 1, 5);
}

double pressure_at_height(const FluidGrid& g, double z) {
  const std::size_t nz = g.cells[2];
  const double s =
      (std::clamp(z, g.z_bottom, g.z_top) - g.z_bottom) / g.dz();  // in cells from the base
  if (s <= 0.5)
    return base_surface_pressure(g) +
           s / 0.5 * (layer_mean_pressure(g, 0) - base_surface_pressure(g));
  if (s >= static_cast<double>(nz) - 0.5) {
    const double top = top_surface_pressure(g), centre = layer_mean_pressure(g, nz - 1);
    return centre + (s - (static_cast<double>(nz) - 0.5)) / 0.5 * (top - centre);
  }
  const auto below = static_cast<std::size_t>(std::floor(s - 0.5));
  const double w = s - 0.5 - static_cast<double>(below);
  return (1 - w) * layer_mean_pressure(g, below) + w * layer_mean_pressure(g, below + 1);
}

double darcy_velocity_z(const FluidGrid& g, std::size_t c) {
  if (g.carries_velocity) return relative_superficial(g, c);
  const std::size_t layer = layer_size(g), iz = c / layer, iy = (c % layer) / g.cells[0],
                    ix = c % g.cells[0];
  return -g.permeability[c] / g.fluid.viscosity * pressure_gradient(g, ix, iy, iz)[2];
}

double vertical_flux(const FluidGrid& g, std::size_t face) {
  const std::size_t nz = g.cells[2];
  const double area = g.dx() * g.dy();
  double q = 0;
  if (g.carries_velocity && face == 0) {  // the solver's own base flux, less the solid's part
    q = g.base_inflow;
    for (std::size_t c = 0; c < layer_size(g); ++c) q -= g.porosity(c) * g.solid_vz[c] * area;
    return q;
  }
  for (std::size_t iy = 0; iy < g.cells[1]; ++iy)
    for (std::size_t ix = 0; ix < g.cells[0]; ++ix) {
      if (g.carries_velocity) {
        const std::size_t below = g.index(ix, iy, face == 0 ? 0 : face - 1),
                          above = g.index(ix, iy, face == nz ? nz - 1 : face);
        q += 0.5 * (relative_superficial(g, below) + relative_superficial(g, above)) * area;
      } else {
        q += (face == 0 ? darcy_face_velocity(g, ix, iy, 0, 4)
                        : darcy_face_velocity(g, ix, iy, face - 1, 5)) *
             area;
      }
    }
  return q;
}

std::size_t nearest_face(const FluidGrid& g, double z) {
  const double s = std::round((z - g.z_bottom) / g.dz());
  return static_cast<std::size_t>(std::clamp(s, 0.0, static_cast<double>(g.cells[2])));
}

}  // namespace quicksand
