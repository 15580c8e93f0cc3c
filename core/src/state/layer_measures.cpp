#include "quicksand/state/layer_measures.hpp"

#include <algorithm>
#include <limits>

#include "quicksand/state/height_bins.hpp"

namespace quicksand::shear {

PlateStresses plate_stresses(const RigidPlate& plate) {
  const double area = plate.area;
  return {-plate.contact_force[0] / area, (plate.contact_force[2] + plate.fluid_force[2]) / area,
          plate.contact_force[2] / area};
}

LayerPressures layer_pressures(const FluidGrid& g) {
  LayerPressures p;
  if (!g.active) return p;
  p.base = g.base_pressure;
  p.top = g.top == TopCondition::drained ? 0.0 : g.top_pressure;
  for (const double v : g.pressure) p.mean += v;
  if (!g.pressure.empty()) p.mean /= static_cast<double>(g.pressure.size());
  return p;
}

LayerBounds layer_bounds(const SimulationState& state, std::size_t top, std::optional<std::size_t> bottom) {
  if (state.fluid.active) return {state.fluid.z_bottom, state.fluid.z_top};
  const auto& p = state.particles;
  LayerBounds b{bottom ? -std::numeric_limits<double>::infinity() : 0.0, std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] == static_cast<std::int32_t>(top)) b.top = std::min(b.top, p.z[i] - p.radius[i]);
    if (bottom && p.body[i] == static_cast<std::int32_t>(*bottom)) b.bottom = std::max(b.bottom, p.z[i] + p.radius[i]);
  }
  return b;
}

double layer_area(const SimulationState& state, std::size_t top) {
  return state.fluid.active ? state.fluid.area() : state.plates[top].area;
}

double bulk_porosity(const SimulationState& state, std::size_t top, const LayerBounds& bounds) {
  const double solid = bin_solid_volumes(state.particles, {bounds.bottom, bounds.top, 1})[0];
  return 1.0 - solid / (layer_area(state, top) * bounds.height());
}

}  // namespace quicksand::shear
