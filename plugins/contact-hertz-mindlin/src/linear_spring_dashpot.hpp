#pragma once
#include <cmath>
#include <numbers>

#include "contact_forces.hpp"
#include "material_pairs.hpp"
#include "quicksand/interfaces/contact_model.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::contact {

/// Coefficients of one material pair for the linear spring-dashpot law.
struct LinearCoefficients {
  double kn;        ///< normal stiffness, N/m
  double kt;        ///< tangential stiffness, N/m
  double damping_ratio;  ///< |ln e| / sqrt(pi^2 + ln^2 e) of the pair's restitution (1 at e = 0)
  double eta_t_factor;  ///< tangential / normal damping coefficient
  double friction;  ///< Coulomb coefficient
  double rolling_friction = 0;
};

/// Linear spring-dashpot force of one contact: F_n = max(0, k_n delta + eta_n v_n) with
/// eta_n = 2 sqrt(m* k_n) |ln e| / sqrt(pi^2 + ln^2 e) (exact rebound e without clipping; critical
/// damping at e = 0), and a
/// tangential spring k_t with dashpot eta_t = factor eta_n under a Coulomb cap. Cundall & Strack
/// (1979); the MFIX-DEM default (Garg et al. 2012).
inline ContactOutput linear_spring_dashpot(const ContactInput& in, const LinearCoefficients& c, double* spring) {
  ContactOutput out;
  double v_t[3], slip[3];  // the dashpots' tangential velocity; the step's tangential velocity
  const double vn = split_velocity(in.dashpot_velocity, in.normal, v_t);
  split_velocity(in.velocity, in.normal, slip);
  const double eta_n = 2 * std::sqrt(in.m_eff * c.kn) * c.damping_ratio;
  const double total = c.kn * in.overlap + eta_n * vn;
  out.normal_force = total > 0.0 ? total : 0.0;  // never attractive
  advance_spring(spring, in.normal, slip, in.dt);
  coulomb_tangential(spring, v_t, c.kt, c.eta_t_factor * eta_n, c.friction, out.normal_force, out.tangential);
  return out;
}

/// The linear spring-dashpot model of MFIX-DEM (schemas/contact/linear_spring_dashpot.schema.json).
class LinearSpringDashpot final : public ContactModel {
 public:
  explicit LinearSpringDashpot(Parameters& params);
  std::size_t history_size() const override { return 3; }
  void initialize(const SimulationState& state) override;
  /// t_c / steps_per_collision with t_c = pi sqrt(m*/k_n), m* = m/2 of the lightest particle
  /// (the undamped contact time, the shortest: damping lengthens it), as MFIX-DEM's DTSOLID.
  double default_time_step(const SimulationState& state) const override;
  /// t_c / min_steps_per_collision (5, the schema's least steps_per_collision): a longer step
  /// resolves a collision in fewer than 5 steps (velocity Verlet is unstable past t_c / (pi/2)).
  double max_stable_time_step(const SimulationState& state) const override;
  static constexpr double min_steps_per_collision = 5;
  void add_forces(ContactView& view) override;

 private:
  double kn_, kt_ratio_, eta_t_factor_, steps_per_collision_;
  Rolling rolling_;
  std::vector<PairOverride> pairs_;
  PairTable<LinearCoefficients> table_;
  ContactScratch<LinearCoefficients> scratch_;  ///< the force passes' scratch (per model: no state shared between cases)
};

}  // namespace quicksand::contact
