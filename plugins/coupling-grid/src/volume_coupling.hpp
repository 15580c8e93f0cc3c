#pragma once
#include <array>
#include <vector>

#include "deposit_kernels.hpp"
#include "quicksand/interfaces/particle_grid_coupling.hpp"

namespace quicksand::coupling {

/// The three axes of a fluid grid: x and y periodic or walled as the grid is, z bounded by the fluid domain.
std::array<Axis, 3> grid_axes(const FluidGrid& g);

/// Volume-averaging coupling over state.fluid with per-axis weights from `weights_along`:
/// deposits solid volume, velocity and diameter, and interpolates with the same weights, so
/// that the sum of the particle forces equals the grid's integral of the fluid force density.
/// Fluid force on particle i (docs/conventions.md): with a Darcy solver (no fluid velocity)
/// -V_i grad p / (1 - phi); with a velocity field f_i (u_f - v_i) - V_i grad p; plus buoyancy
/// -rho_f V_i g. An undrained top plate feels p_top A upward.
class VolumeCoupling : public ParticleGridCoupling {
 public:
  void particles_to_grid(SimulationState& state, const DragLaw& drag) override;
  void compute_fluid_forces(SimulationState& state) override;

 protected:
  /// Weights of a particle of radius r at coordinate x along `axis` (0, 1, 2).
  virtual AxisWeights weights_along(const Axis& axis, int k, double x, double r) const = 0;

 private:
  void deposit_drag(SimulationState& state, const DragLaw& drag) const;
  void for_each_cell(const std::array<Axis, 3>& axes, const ParticleArrays& p, std::size_t i, const FluidGrid& g,
                     auto&& visit) const;
  std::vector<double> force_density_[3];  // scratch: grad p / (1 - phi) per cell, Pa/m
  std::vector<double> drag_[3];           // scratch: each particle's drag force, N (with a fluid velocity)
};

}  // namespace quicksand::coupling
