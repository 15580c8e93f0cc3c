#include "quicksand/fluid/fluid_grid.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

namespace quicksand {

bool GridLayout::rounded(int axis) const {
  const auto a = static_cast<std::size_t>(axis);
  return std::abs(cell_size[a] - requested[a]) > 1e-9 * requested[a];
}

std::vector<std::vector<double>*> FluidGrid::all_fields() {
  return {&solid_volume, &solid_vx, &solid_vy, &solid_vz, &diameter, &drag_sum, &drag_vx,  &drag_vy,
          &drag_vz,      &pressure, &permeability, &fluid_vx, &fluid_vy, &fluid_vz};
}

std::vector<const std::vector<double>*> FluidGrid::all_fields() const {
  const auto fields = const_cast<FluidGrid*>(this)->all_fields();  // the same list, read-only
  return {fields.begin(), fields.end()};
}

void FluidGrid::allocate() {
  const std::size_t n = count();
  for (auto* field : all_fields()) field->assign(n, 0.0);
}

void FluidGrid::save(io::BinaryWriter& out) const {
  out.value(active), out.value(cells), out.value(x0), out.value(y0), out.value(lx), out.value(ly);
  out.value(z_bottom), out.value(z_top), out.value(v_bottom), out.value(v_top);
  out.value(bottom_plate), out.value(top_plate), out.value(bottom_offset), out.value(top_offset);
  out.value(fluid), out.value(top), out.value(base_pressure), out.value(base_pressure_controlled), out.value(top_pressure), out.value(base_inflow), out.value(base_volume),
      out.value(carries_velocity);
  out.value(drag_on_particles);
  for (const auto* field : all_fields()) out.vector(*field);
}

namespace {
[[noreturn]] void damaged(const std::string& what) { throw io::CheckpointError("damaged checkpoint: " + what); }
}  // namespace

void FluidGrid::restore(io::BinaryReader& in) {
  active = in.flag("the fluid grid's 'active'");
  in.value(cells), in.value(x0), in.value(y0), in.value(lx), in.value(ly);
  in.value(z_bottom), in.value(z_top), in.value(v_bottom), in.value(v_top);
  in.value(bottom_plate), in.value(top_plate), in.value(bottom_offset), in.value(top_offset);
  in.value(fluid);
  const auto condition = in.value<std::uint8_t>();
  if (condition > static_cast<std::uint8_t>(TopCondition::undrained)) damaged(fmt::format("the fluid grid's top condition is {}", condition));
  top = static_cast<TopCondition>(condition);
  in.value(base_pressure);
  base_pressure_controlled = in.flag("the fluid grid's 'base_pressure_controlled'");
  in.value(top_pressure), in.value(base_inflow), in.value(base_volume);
  carries_velocity = in.flag("the fluid grid's 'carries_velocity'");
  in.value(drag_on_particles);
  // The cell count, without overflow (more cells than the bytes left could hold is refused):
  // each field must then hold that many values.
  const std::size_t limit = in.remaining() / sizeof(double);
  std::size_t n = 1;
  for (const std::size_t c : cells) {
    if (c != 0 && n > limit / c)
      damaged(fmt::format("the fluid grid claims {} x {} x {} cells, more than the file holds", cells[0], cells[1], cells[2]));
    n *= c;
  }
  for (auto* field : all_fields()) {
    in.vector(*field);
    if (field->size() != n) damaged(fmt::format("a fluid field has {} values for {} cells", field->size(), n));
    for (const double v : *field)
      if (!std::isfinite(v)) damaged(fmt::format("a fluid field holds {}", v));
  }
  for (const double v : {x0, y0, lx, ly, z_bottom, z_top, v_bottom, v_top, bottom_offset, top_offset, fluid.density,
                         fluid.viscosity, fluid.compressibility, base_pressure, top_pressure, base_inflow, base_volume,
                         drag_on_particles[0], drag_on_particles[1], drag_on_particles[2]})
    if (!std::isfinite(v)) damaged(fmt::format("the fluid grid holds {}", v));
  if (active && (n == 0 || !(lx > 0) || !(ly > 0) || !(z_top > z_bottom)))
    damaged(fmt::format("the fluid grid has {} x {} x {} cells over {} x {} m from z = {} to {} m", cells[0], cells[1],
                        cells[2], lx, ly, z_bottom, z_top));
}

namespace {
// Flux-continuous pressure on the face between cells a and b (equal half-distances): the
// permeability-weighted mean, the plain mean where neither has a permeability yet.
double interior_face(const FluidGrid& g, std::size_t a, std::size_t b) {
  const double ka = g.permeability[a], kb = g.permeability[b];
  if (ka + kb <= 0) return 0.5 * (g.pressure[a] + g.pressure[b]);
  return (ka * g.pressure[a] + kb * g.pressure[b]) / (ka + kb);
}

}  // namespace

std::array<std::size_t, 6> face_neighbours(const FluidGrid& g, std::size_t ix, std::size_t iy, std::size_t iz) {
  const auto [nx, ny, nz] = g.cells;
  const bool px = g.periodic[0], py = g.periodic[1];
  return {ix > 0 || px ? g.index(wrap_prev(ix, nx), iy, iz) : no_neighbour,
          ix + 1 < nx || px ? g.index(wrap_next(ix, nx), iy, iz) : no_neighbour,
          iy > 0 || py ? g.index(ix, wrap_prev(iy, ny), iz) : no_neighbour,
          iy + 1 < ny || py ? g.index(ix, wrap_next(iy, ny), iz) : no_neighbour,
          iz > 0 ? g.index(ix, iy, iz - 1) : no_neighbour,
          iz + 1 < nz ? g.index(ix, iy, iz + 1) : no_neighbour};
}

std::array<double, 6> face_pressures(const FluidGrid& g, std::size_t ix, std::size_t iy, std::size_t iz) {
  const std::size_t c = g.index(ix, iy, iz);
  const auto nb = face_neighbours(g, ix, iy, iz);
  std::array<double, 6> f{};
  for (std::size_t k = 0; k < 6; ++k) f[k] = nb[k] == no_neighbour ? g.pressure[c] : interior_face(g, c, nb[k]);  // walls: no flux
  if (iz == 0) f[4] = g.base_pressure;
  if (nb[5] == no_neighbour) f[5] = g.top == TopCondition::drained ? 0.0 : g.pressure[c];
  return f;
}

std::array<double, 3> pressure_gradient(const FluidGrid& g, std::size_t ix, std::size_t iy, std::size_t iz) {
  const auto f = face_pressures(g, ix, iy, iz);
  return {(f[1] - f[0]) / g.dx(), (f[3] - f[2]) / g.dy(), (f[5] - f[4]) / g.dz()};
}

}  // namespace quicksand
