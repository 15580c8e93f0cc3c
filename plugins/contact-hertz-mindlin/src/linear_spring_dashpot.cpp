#include "linear_spring_dashpot.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "restitution.hpp"

#include <algorithm>

namespace quicksand::contact {

LinearSpringDashpot::LinearSpringDashpot(Parameters& params)
    : kn_(params.number("normal_stiffness")),
      kt_ratio_(params.number("tangential_ratio")),
      eta_t_factor_(params.number("tangential_damping_ratio")),
      steps_per_collision_(params.number("steps_per_collision")),
      rolling_(params.string("rolling_resistance") == "constant_torque" ? Rolling::constant_torque : Rolling::none),
      pairs_(read_pair_overrides(params.raw("pairs"))) {}

namespace {
// The undamped contact time pi sqrt(m*/k_n) of the lightest pair, m* = m/2 (0 without particles).
double shortest_contact_time(const ParticleArrays& p, double kn) {
  double lightest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i) lightest = std::min(lightest, p.mass[i]);
  return p.size() ? std::numbers::pi * std::sqrt(0.5 * lightest / kn) : 0.0;
}
}  // namespace

double LinearSpringDashpot::default_time_step(const SimulationState& state) const {
  return shortest_contact_time(state.particles, kn_) / steps_per_collision_;
}

double LinearSpringDashpot::max_stable_time_step(const SimulationState& state) const {
  const double t_c = shortest_contact_time(state.particles, kn_);
  return t_c > 0 ? t_c / min_steps_per_collision : std::numeric_limits<double>::infinity();
}

void LinearSpringDashpot::initialize(const SimulationState& state) {
  const auto& m = state.materials;
  table_.resize(m.size());
  for (std::size_t a = 0; a < m.size(); ++a)
    for (std::size_t b = 0; b < m.size(); ++b) {
      const PairProperties pair = pair_properties(m, static_cast<std::int32_t>(a), static_cast<std::int32_t>(b), pairs_);
      const LinearCoefficients c{kn_, kt_ratio_ * kn_, damping_ratio(pair.restitution), eta_t_factor_, pair.friction,
                                 pair.rolling_friction};
      table_.at(a, b) = c;
      table_.rigid_wall(a, b) = c;  // k_n is the case's, not the materials': a rigid wall changes nothing
    }
}

void LinearSpringDashpot::add_forces(ContactView& view) {
  add_contact_forces(view, table_, rolling_, scratch_, [](const ContactInput& in, const LinearCoefficients& c, double* history) {
    return linear_spring_dashpot(in, c, history);
  });
}

}  // namespace quicksand::contact
