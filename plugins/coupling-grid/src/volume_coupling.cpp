#include "volume_coupling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "quicksand/fluid/fluid_audit.hpp"
#include "quicksand/parallel/threads.hpp"

namespace quicksand::coupling {

namespace {
double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }
}  // namespace

std::array<Axis, 3> grid_axes(const FluidGrid& g) {
  return {Axis{g.x0, g.dx(), g.cells[0], g.periodic[0]}, Axis{g.y0, g.dy(), g.cells[1], g.periodic[1]},
          Axis{g.z_bottom, g.dz(), g.cells[2], false}};
}

void VolumeCoupling::for_each_cell(const std::array<Axis, 3>& axes, const ParticleArrays& p, std::size_t i,
                                   const FluidGrid& g, auto&& visit) const {
  const AxisWeights wx = weights_along(axes[0], 0, p.x[i], p.radius[i]);
  const AxisWeights wy = weights_along(axes[1], 1, p.y[i], p.radius[i]);
  const AxisWeights wz = weights_along(axes[2], 2, p.z[i], p.radius[i]);
  for (std::size_t c = 0; c < wz.count; ++c)
    for (std::size_t b = 0; b < wy.count; ++b)
      for (std::size_t a = 0; a < wx.count; ++a)
        visit(g.index(wx.cell[a], wy.cell[b], wz.cell[c]), wx.weight[a] * wy.weight[b] * wz.weight[c]);
}

void VolumeCoupling::particles_to_grid(SimulationState& state, const DragLaw& drag) {
  FluidGrid& g = state.fluid;
  const ParticleArrays& p = state.particles;
  for (auto* f : {&g.solid_volume, &g.solid_vx, &g.solid_vy, &g.solid_vz, &g.diameter}) std::fill(f->begin(), f->end(), 0.0);
  const auto axes = grid_axes(g);
  double diameter_sum = 0, volume_sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!in_fluid_domain(g, p, i)) continue;
    const double v = sphere_volume(p.radius[i]);
    diameter_sum += v * 2 * p.radius[i], volume_sum += v;
    for_each_cell(axes, p, i, g, [&](std::size_t c, double w) {
      g.solid_volume[c] += w * v;
      g.solid_vx[c] += w * v * p.vx[i];
      g.solid_vy[c] += w * v * p.vy[i];
      g.solid_vz[c] += w * v * p.vz[i];
      g.diameter[c] += w * v * 2 * p.radius[i];
    });
  }
  if (state.comm.distributed()) {  // each rank deposited its own particles: the grid holds the sums
    for (auto* f : {&g.solid_volume, &g.solid_vx, &g.solid_vy, &g.solid_vz, &g.diameter}) state.comm.sum(*f);
    diameter_sum = state.comm.sum(diameter_sum), volume_sum = state.comm.sum(volume_sum);
  }
  const double mean_diameter = volume_sum > 0 ? diameter_sum / volume_sum : 0.0;
  for (std::size_t c = 0; c < g.count(); ++c) {
    const double v = g.solid_volume[c];
    if (v > 0) {
      g.solid_vx[c] /= v, g.solid_vy[c] /= v, g.solid_vz[c] /= v, g.diameter[c] /= v;
    } else {
      g.diameter[c] = mean_diameter;
    }
  }
  if (g.carries_velocity) deposit_drag(state, drag);
}

// Each particle's drag coefficient at its interpolated porosity and slip (the fluid velocity
// of the last step), and its sums over the cells with the deposit's weights.
void VolumeCoupling::deposit_drag(SimulationState& state, const DragLaw& drag) const {
  FluidGrid& g = state.fluid;
  ParticleArrays& p = state.particles;
  for (auto* f : {&g.drag_sum, &g.drag_vx, &g.drag_vy, &g.drag_vz}) std::fill(f->begin(), f->end(), 0.0);
  const auto axes = grid_axes(g);
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.drag_coefficient[i] = 0;
    if (!in_fluid_domain(g, p, i)) continue;
    double u[3] = {0, 0, 0}, porosity = 0;
    for_each_cell(axes, p, i, g, [&](std::size_t c, double w) {
      u[0] += w * g.fluid_vx[c], u[1] += w * g.fluid_vy[c], u[2] += w * g.fluid_vz[c];
      porosity += w * g.porosity(c);
    });
    const double slip[3] = {u[0] - p.vx[i], u[1] - p.vy[i], u[2] - p.vz[i]};
    const double speed = std::sqrt(slip[0] * slip[0] + slip[1] * slip[1] + slip[2] * slip[2]);
    const double f =
        drag.coefficient({std::clamp(porosity, 1e-3, 1.0), 2 * p.radius[i], speed, g.fluid.density, g.fluid.viscosity});
    p.drag_coefficient[i] = f;
    for_each_cell(axes, p, i, g, [&](std::size_t c, double w) {
      g.drag_sum[c] += w * f;
      g.drag_vx[c] += w * f * p.vx[i], g.drag_vy[c] += w * f * p.vy[i], g.drag_vz[c] += w * f * p.vz[i];
    });
  }
  if (state.comm.distributed())
    for (auto* f : {&g.drag_sum, &g.drag_vx, &g.drag_vy, &g.drag_vz}) state.comm.sum(*f);
}

void VolumeCoupling::compute_fluid_forces(SimulationState& state) {
  FluidGrid& g = state.fluid;
  ParticleArrays& p = state.particles;
  const std::size_t n = g.count();
  for (auto& f : force_density_) f.assign(n, 0.0);
  const double cell_volume = g.cell_volume();
  // Per cell: grad p, divided by the solid fraction with a Darcy solver (pressure gradient and
  // drag together, docs/conventions.md).
  for (std::size_t iz = 0; iz < g.cells[2]; ++iz)
    for (std::size_t iy = 0; iy < g.cells[1]; ++iy)
      for (std::size_t ix = 0; ix < g.cells[0]; ++ix) {
        const std::size_t c = g.index(ix, iy, iz);
        const auto grad = pressure_gradient(g, ix, iy, iz);
        const double solid = g.solid_volume[c] / cell_volume;
        const double scale = g.carries_velocity ? 1.0 : (solid > 0 ? 1.0 / solid : 0.0);
        for (int k = 0; k < 3; ++k) force_density_[k][c] = grad[k] * scale;
      }
  const auto axes = grid_axes(g);
  const double rho = g.fluid.density;
  // Each particle on its own, split among the threads; the drag's total is then summed in
  // particle order, so that it has the same bits whatever the threads.
  const std::size_t particles = p.size();
  for (auto& d : drag_) d.assign(g.carries_velocity ? particles : 0, 0.0);
#pragma omp parallel for schedule(static) if (particles >= parallel::threshold())
  for (std::size_t i = 0; i < particles; ++i) {
    p.fluid_fx[i] = p.fluid_fy[i] = p.fluid_fz[i] = 0.0;
    if (!in_fluid_domain(g, p, i)) continue;
    const double v = sphere_volume(p.radius[i]);
    double f[3] = {-rho * v * state.gravity[0], -rho * v * state.gravity[1], -rho * v * state.gravity[2]};  // buoyancy
    double u[3] = {0, 0, 0};
    for_each_cell(axes, p, i, g, [&](std::size_t c, double w) {
      for (int k = 0; k < 3; ++k) f[k] -= w * v * force_density_[k][c];
      u[0] += w * g.fluid_vx[c], u[1] += w * g.fluid_vy[c], u[2] += w * g.fluid_vz[c];
    });
    if (g.carries_velocity) {  // drag f_i (u_f - v_i), f_i of the deposit
      const double drag[3] = {p.drag_coefficient[i] * (u[0] - p.vx[i]), p.drag_coefficient[i] * (u[1] - p.vy[i]),
                              p.drag_coefficient[i] * (u[2] - p.vz[i])};
      for (int k = 0; k < 3; ++k) f[k] += drag[k], drag_[k][i] = drag[k];
    }
    p.fluid_fx[i] = f[0], p.fluid_fy[i] = f[1], p.fluid_fz[i] = f[2];
  }
  for (int k = 0; k < 3; ++k) {
    double sum = 0;
    for (const double d : drag_[k]) sum += d;
    g.drag_on_particles[k] = sum;
  }
  state.comm.sum(g.drag_on_particles, 3);
  for (auto& plate : state.plates) plate.fluid_force = {0, 0, 0};
  if (g.top == TopCondition::undrained && g.top_plate >= 0)
    state.plates[static_cast<std::size_t>(g.top_plate)].fluid_force[2] = g.top_pressure * g.area();
}

}  // namespace quicksand::coupling
