#pragma once
#include <Eigen/Sparse>
#include <array>
#include <vector>

#include "quicksand/interfaces/fluid_solver.hpp"
#include "quicksand/parameters.hpp"
#include "quicksand/time_function.hpp"

namespace quicksand::vans {

/// The locally volume-averaged incompressible equations of the reference paper (Anderson &
/// Jackson 1967; Kafui et al. 2002; MFIX-DEM "model A", docs/theory.md §4.1) on the grid of
/// state.fluid:
///   d eps/dt + div(eps u) = 0,
///   rho (d(eps u)/dt + div(eps u u)) = -eps grad p + mu div(eps grad u) - sum f_i (u - v_i) / V,
/// p the excess pressure over hydrostatic (so gravity is balanced and buoyancy goes to the
/// particles). One projection per fluid step with the interphase drag implicit: the momentum
/// balance gives u = u^ - a grad p, a = eps / (rho eps / dt + B), B the deposited drag per
/// volume, and the mixture continuity div((1 - eps) u_s + eps u) = 0 an elliptic equation for p
/// (Eigen conjugate gradients) whose face fluxes conserve volume exactly. In the Darcy limit
/// (B large, steady) eps (u - u_s) = -(eps^2 / B) grad p: Darcy with k = mu eps^2 / beta, the
/// incompressible limit of darcy_compressible with its drag-law permeability. Advection first
/// order upwind and viscosity explicit. Bounds: the base and a drained top are open (fluid
/// passes through with zero normal gradient of the velocity), an undrained top is a no-slip
/// impermeable plate. The base is held at p_base(t) or, with an inflow, takes the superficial
/// velocity U(t) with a uniform base pressure solved for (a plenum). With one-way coupling the
/// fluid is computed as if no particles were there (eps = 1, B = 0) and the particles still feel
/// it. Parameters: schemas/fluid/vans_incompressible.schema.json.
class VansIncompressible final : public FluidSolver {
 public:
  explicit VansIncompressible(Parameters& params);
  bool has_fluid() const override { return true; }
  /// Refuses base "inflow" where a controller drives the base pressure.
  void check(const SimulationState& state, const DragLaw& drag) const override;
  void initialize(SimulationState& state, const RunContext& run, const DragLaw& drag) override;
  void advance(SimulationState& state, double dt) override;
  double next_time_step() const override;
  void save(io::BinaryWriter& out) const override { out.value(proposal_); }
  void restore(io::BinaryReader& in) override { in.value(proposal_); }

 private:
  struct Predictor {
    std::vector<double> u[3];  // u^ per cell, m/s
    std::vector<double> a;     // eps / (rho eps / dt + B), m^3 s / kg
    std::vector<double> eps;   // clamped porosity
  };
  Predictor predict(const FluidGrid& g, double dt) const;
  std::array<double, 3> explicit_terms(const FluidGrid& g, std::size_t ix, std::size_t iy, std::size_t iz,
                                       const std::vector<double>& eps) const;
  void add_bound_terms(const FluidGrid& g, std::size_t c, bool base, double eps, std::array<double, 3>& e) const;
  void solve_pressure(FluidGrid& g, const Predictor& pr, double now) const;
  /// The base pressure unknown's row with an inflow base: sum over the base faces of t (p_b - p)
  /// = the prescribed mixture flux less the predicted one, m^3/s.
  void add_plenum_row(const FluidGrid& g, const Predictor& pr, double now, std::vector<Eigen::Triplet<double>>& entries,
                      Eigen::VectorXd& b) const;
  void correct(FluidGrid& g, const Predictor& pr);

  FluidProperties fluid_;
  TopCondition top_;
  TimeFunction base_pressure_;
  bool inflow_;                // the base prescribes the flux (base_velocity), else the pressure
  TimeFunction base_velocity_;  // superficial fluid velocity through the base, upward, m/s
  double min_porosity_, tolerance_, courant_;
  bool advection_;
  bool one_way_;  // the fluid ignores the particles (porosity 1, no drag sink)
  std::array<double, 3> initial_velocity_;  // m/s, the fluid velocity everywhere at the start
  double proposal_ = 0;
};

}  // namespace quicksand::vans
