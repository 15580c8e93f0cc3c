#include "linear_spring_dashpot.hpp"

#include <algorithm>

namespace quicksand::contact {

LinearSpringDashpot::LinearSpringDashpot(Parameters& params)
    : kn_(params.number("normal_stiffness")),
      kt_ratio_(params.number("tangential_ratio")),
      eta_t_factor_(params.number("tangential_damping_ratio")),
      rolling_(params.string("rolling_resistance") == "constant_torque" ? Rolling::constant_torque : Rolling::none) {}

void LinearSpringDashpot::initialize(const SimulationState& state) {
  const auto& m = state.materials;
  table_.resize(m.size());
  for (std::size_t a = 0; a < m.size(); ++a)
    for (std::size_t b = 0; b < m.size(); ++b) {
      const Material &ma = m[static_cast<std::int32_t>(a)], &mb = m[static_cast<std::int32_t>(b)];
      table_.at(a, b) = LinearCoefficients{kn_, kt_ratio_ * kn_, std::abs(std::log(std::min(ma.restitution, mb.restitution))),
                                           eta_t_factor_, std::min(ma.friction, mb.friction),
                                           std::min(ma.rolling_friction, mb.rolling_friction)};
    }
}

void LinearSpringDashpot::add_forces(ContactView& view) {
  add_contact_forces(view, table_, rolling_, touching_, block_, [](const ContactInput& in, const LinearCoefficients& c, double* history) {
    return linear_spring_dashpot(in, c, history);
  });
}

}  // namespace quicksand::contact
