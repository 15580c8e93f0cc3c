#pragma once
#include <Eigen/Sparse>
#include <vector>

#include "quicksand/interfaces/fluid_solver.hpp"
#include "quicksand/parameters.hpp"
#include "quicksand/time_function.hpp"

namespace quicksand::darcy {

/// Pore-pressure diffusion in a deforming packing with a slightly compressible pore fluid
/// (Goren et al. 2010/2011; docs/theory.md §6.1): phi beta_f dp/dt = div((k/eta) grad p) - div u_s,
/// finite volumes on the grid of state.fluid, implicit (backward Euler) in time, solved by
/// preconditioned conjugate gradients (Eigen). dp/dt follows the moving cells; their motion
/// cancels out of the mixture volume balance, which is why the source is div u_s with u_s the
/// deposited solid velocity and the plates' velocities on the bottom and top faces. Base: the
/// prescribed p_base(t), or an inflow (a Neumann condition: the Darcy flux A U(t) enters through
/// the base, whose pressure is one more unknown, uniform over it); top: drained (p = 0) or
/// undrained (no flux relative to the plate).
/// Parameters: schemas/fluid/darcy_compressible.schema.json.
class DarcyCompressible final : public FluidSolver {
 public:
  explicit DarcyCompressible(Parameters& params);
  bool has_fluid() const override { return true; }
  void check(const SimulationState& state, const DragLaw& drag) const override;
  void initialize(SimulationState& state, const RunContext& run, const DragLaw& drag) override;
  void advance(SimulationState& state, double dt) override;
  double next_time_step() const override;
  void save(io::BinaryWriter& out) const override;
  void restore(io::BinaryReader& in) override;

 private:
  void update_permeability(FluidGrid& g) const;
  void assemble(const FluidGrid& g, double dt, double base_flux, Eigen::SparseMatrix<double>& a, Eigen::VectorXd& b) const;
  double solid_divergence(const FluidGrid& g, std::size_t ix, std::size_t iy, std::size_t iz) const;
  /// Fluid volume flux into the domain through the base, m^3/s (Darcy, base face to the first layer).
  double base_inflow(const FluidGrid& g) const;
  void propose_next_step(const FluidGrid& g, const Eigen::VectorXd& before, double dt);

  FluidProperties fluid_;
  TopCondition top_;
  TimeFunction base_pressure_;
  bool inflow_;                 // the base prescribes the flux (base_velocity), else the pressure
  TimeFunction base_velocity_;  // Darcy (superficial) velocity through the base, upward, m/s
  bool from_drag_law_;
  double kozeny_constant_, min_porosity_, max_porosity_;
  double pressure_change_, porosity_change_, pressure_scale_, tolerance_;
  double initial_pressure_;  // Pa, uniform
  const DragLaw* drag_ = nullptr;
  std::vector<double> previous_solid_;  // solid volume fraction at the last advance, for the step control
  double proposal_ = 0;                 // next fluid step, s (0 until the first advance)
  std::size_t iterations_ = 0;          // of the last solve
};

}  // namespace quicksand::darcy
