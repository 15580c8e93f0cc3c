#include "hertz_mindlin.hpp"

#include <algorithm>

namespace quicksand::contact {

namespace {
DampingForm damping_form(const std::string& name) {
  if (name == "tsuji") return DampingForm::tsuji;
  if (name == "mfix") return DampingForm::mfix;
  return DampingForm::restitution;
}
}  // namespace

HertzMindlin::HertzMindlin(Parameters& params)
    : damping_(damping_form(params.string("damping"))),
      tangential_factor_(params.string("tangential_stiffness") == "sixteen_thirds" ? 16.0 / 3.0 : 8.0),
      rolling_(params.string("rolling_resistance") == "constant_torque" ? Rolling::constant_torque : Rolling::none) {}

double HertzMindlin::damping_for(double restitution) {
  for (const auto& [e, alpha] : damping_cache_)
    if (e == restitution) return alpha;
  damping_cache_.emplace_back(restitution, hertz_damping(restitution, damping_));
  return damping_cache_.back().second;
}

void HertzMindlin::initialize(const SimulationState& state) {
  const auto& m = state.materials;
  table_.resize(m.size());
  for (std::size_t a = 0; a < m.size(); ++a) {
    for (std::size_t b = 0; b < m.size(); ++b) {
      const Material &ma = m[static_cast<std::int32_t>(a)], &mb = m[static_cast<std::int32_t>(b)];
      Coefficients c;
      c.e_star = 1.0 / ((1 - ma.poisson_ratio * ma.poisson_ratio) / ma.youngs_modulus +
                        (1 - mb.poisson_ratio * mb.poisson_ratio) / mb.youngs_modulus);
      c.g_star = 1.0 / ((2 - ma.poisson_ratio) / ma.shear_modulus() + (2 - mb.poisson_ratio) / mb.shear_modulus());
      c.friction = std::min(ma.friction, mb.friction);
      c.damping = damping_for(std::min(ma.restitution, mb.restitution));
      c.tangential_factor = tangential_factor_;
      c.rolling_friction = std::min(ma.rolling_friction, mb.rolling_friction);
      table_.at(a, b) = c;
    }
  }
}

void HertzMindlin::add_forces(ContactView& view) {
  add_contact_forces(view, table_, rolling_, touching_, block_, [](const ContactInput& in, const Coefficients& c, double* history) {
    return hertz_mindlin(in, c, history);
  });
}

}  // namespace quicksand::contact
