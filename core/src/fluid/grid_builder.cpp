#include "quicksand/fluid/grid_builder.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "quicksand/errors.hpp"

namespace quicksand {

namespace {
std::int32_t plate_index(const std::vector<RigidPlate>& plates, const std::string& name, const std::string& pointer) {
  for (std::size_t k = 0; k < plates.size(); ++k)
    if (plates[k].name == name) return static_cast<std::int32_t>(k);
  std::vector<std::string> names;
  for (const auto& p : plates) names.push_back(p.name);
  throw ParameterError({pointer, fmt::format("there is no plate named '{}'", name),
                        {names.empty() ? std::string("the case has no plates: give a height with \"z\" instead")
                                       : fmt::format("one of: {}", fmt::join(names, ", "))}});
}

// The inner surface of plate `k`: the highest top of its members (upward) or the lowest bottom.
double inner_surface(const ParticleArrays& p, std::int32_t k, bool upward) {
  double z = upward ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] != k) continue;
    z = upward ? std::max(z, p.z[i] + p.radius[i]) : std::min(z, p.z[i] - p.radius[i]);
  }
  return z;
}

std::size_t cells_along(double length, double cell) {
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(length / cell)));
}
}  // namespace

FluidGrid make_fluid_grid(const GridSpec& spec, const SimulationState& state) {
  const Box& box = state.domain.box;
  for (int k = 0; k < 2; ++k)
    if (!(box.length(k) > 0))  // a walled axis still needs the box's extent for the fluid walls
      throw ParameterError({"/domain/upper", fmt::format("the fluid grid needs a box of some extent along {}", k == 0 ? "x" : "y"),
                            {"set /domain/upper above /domain/lower"}});
  FluidGrid g;
  g.periodic = {box.periodic[0], box.periodic[1]};
  g.active = true;
  g.x0 = box.lower[0], g.y0 = box.lower[1];
  g.lx = box.length(0), g.ly = box.length(1);
  auto place = [&](const GridBound& b, const std::string& pointer, bool bottom) {
    if (b.plate.empty()) return std::pair<std::int32_t, double>{-1, b.z};
    const std::int32_t k = plate_index(state.plates, b.plate, pointer + "/plate");
    return std::pair<std::int32_t, double>{k, inner_surface(state.particles, k, bottom)};
  };
  const auto [bottom_plate, z_bottom] = place(spec.bottom, "/grid/bottom", true);
  const auto [top_plate, z_top] = place(spec.top, "/grid/top", false);
  if (!(z_top > z_bottom))
    throw ParameterError({"/grid", fmt::format("the fluid domain has no height: bottom at {} m, top at {} m", z_bottom, z_top),
                          {"the top bound must lie above the bottom bound"}});
  g.bottom_plate = bottom_plate, g.top_plate = top_plate;
  g.z_bottom = z_bottom, g.z_top = z_top;
  auto displacement = [&](std::int32_t k) { return k < 0 ? 0.0 : state.plates[static_cast<std::size_t>(k)].displacement[2]; };
  g.bottom_offset = z_bottom - displacement(bottom_plate);
  g.top_offset = z_top - displacement(top_plate);
  g.layout = grid_layout(spec, {g.lx, g.ly, z_top - z_bottom});
  g.cells = g.layout.cells;
  g.allocate();
  follow_plates(g, state.plates);
  return g;
}

GridLayout grid_layout(const GridSpec& spec, const std::array<double, 3>& lengths) {
  static constexpr const char* spans[3] = {"the box's x length", "the box's y length", "the layer's height"};
  // Counted in double first: a 1e20 m box over 1 mm cells must be refused, not rounded into an
  // overflowing integer (llround of 1e23 is undefined) or a grid no index can address.
  double total = 1;
  for (std::size_t a = 0; a < 3; ++a) {
    const double along = std::max(1.0, std::round(lengths[a] / spec.cell_size[a]));
    if (!std::isfinite(along) || !(along <= max_grid_cells))
      throw ParameterError({"/grid/cell_size", fmt::format("{} ({:.6g} m) over a cell edge of {:.6g} m is {:.6g} cells",
                                                           spans[a], lengths[a], spec.cell_size[a], along),
                            {fmt::format("allowed: at most {:.0e} cells in all", max_grid_cells)}});
    total *= along;
  }
  if (!(total <= max_grid_cells))
    throw ParameterError({"/grid/cell_size", fmt::format("the fluid grid would have {:.6g} cells", total),
                          {fmt::format("allowed: at most {:.0e} cells in all; give a larger cell_size", max_grid_cells)}});
  GridLayout l;
  l.requested = spec.cell_size;
  for (std::size_t a = 0; a < 3; ++a) {
    l.cells[a] = cells_along(lengths[a], spec.cell_size[a]);
    l.cell_size[a] = lengths[a] / static_cast<double>(l.cells[a]);
  }
  return l;
}

std::vector<std::string> grid_rounding_warnings(const GridLayout& l) {
  static constexpr const char* axes[3] = {"x", "y", "z"};
  static constexpr const char* spans[3] = {"the box's x length", "the box's y length", "the layer's height"};
  std::vector<std::string> lines;
  for (std::size_t a = 0; a < 3; ++a) {
    if (!l.rounded(static_cast<int>(a))) continue;
    const double length = l.cell_size[a] * static_cast<double>(l.cells[a]);
    lines.push_back(fmt::format("/grid/cell_size: the {} edge {:.6g} m does not divide {} ({:.6g} m): {} cells of {:.6g} m",
                                axes[a], l.requested[a], spans[a], length, l.cells[a], l.cell_size[a]));
  }
  return lines;
}

std::string describe_grid(const GridLayout& l) {
  return fmt::format("fluid grid: {} x {} x {} cells of {:.6g} x {:.6g} x {:.6g} m", l.cells[0], l.cells[1], l.cells[2],
                     l.cell_size[0], l.cell_size[1], l.cell_size[2]);
}

void follow_plates(FluidGrid& g, const std::vector<RigidPlate>& plates) {
  if (g.bottom_plate >= 0) {
    const auto& p = plates[static_cast<std::size_t>(g.bottom_plate)];
    g.z_bottom = g.bottom_offset + p.displacement[2];
    g.v_bottom = p.velocity[2];
  }
  if (g.top_plate >= 0) {
    const auto& p = plates[static_cast<std::size_t>(g.top_plate)];
    g.z_top = g.top_offset + p.displacement[2];
    g.v_top = p.velocity[2];
  }
}

}  // namespace quicksand
