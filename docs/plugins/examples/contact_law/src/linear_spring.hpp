#pragma once
#include "quicksand/interfaces/contact_model.hpp"
#include "quicksand/parameters.hpp"

namespace example_contact {

/// Frictionless linear spring-dashpot contact (schemas/contact/linear_spring.schema.json):
/// F_n = max(0, k delta + 2 zeta sqrt(m* k) v_n) along the line of centres, and along the wall
/// normal for particle-wall contacts (m* = m of the particle). Cundall & Strack (1979).
class LinearSpring final : public quicksand::ContactModel {
 public:
  /// Reads stiffness (N/m), damping_ratio and steps_per_collision.
  explicit LinearSpring(quicksand::Parameters& params);
  /// History-free: no tangential spring.
  std::size_t history_size() const override { return 0; }
  /// Nothing to precompute: the coefficients do not depend on the materials.
  void initialize(const quicksand::SimulationState&) override {}
  /// t_c / steps_per_collision, t_c the undamped contact time of the lightest pair, s.
  double default_time_step(const quicksand::SimulationState& state) const override;
  /// t_c / 5: velocity Verlet needs at least about five steps per contact.
  double max_stable_time_step(const quicksand::SimulationState& state) const override;
  /// Adds the forces of every touching pair and particle-wall contact; writes each pair's
  /// normal_force (0 when apart) and zero tangential force. Per-call data only.
  void add_forces(quicksand::ContactView& view) override;

 private:
  double undamped_contact_time(const quicksand::SimulationState& state) const;
  double k_, zeta_, steps_per_collision_;
};

}  // namespace example_contact
