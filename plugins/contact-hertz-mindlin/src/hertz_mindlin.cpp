#include "hertz_mindlin.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "quicksand/errors.hpp"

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
      rolling_(params.string("rolling_resistance") == "constant_torque" ? Rolling::constant_torque : Rolling::none),
      pairs_(read_pair_overrides(params.raw("pairs"))),
      pointer_(params.pointer()) {}

double HertzMindlin::damping_for(double restitution) {
  for (const auto& [e, alpha] : damping_cache_)
    if (e == restitution) return alpha;
  damping_cache_.emplace_back(restitution, hertz_damping(restitution, damping_));
  return damping_cache_.back().second;
}

HertzMindlin::Coefficients HertzMindlin::coefficients(const MaterialTable& m, std::int32_t a, std::int32_t b,
                                                      bool rigid_b) {
  const Material &ma = m[a], &mb = m[b];
  Coefficients c;
  const double compliance_b = rigid_b ? 0.0 : (1 - mb.poisson_ratio * mb.poisson_ratio) / mb.youngs_modulus;
  const double shear_b = rigid_b ? 0.0 : (2 - mb.poisson_ratio) / mb.shear_modulus();
  c.e_star = 1.0 / ((1 - ma.poisson_ratio * ma.poisson_ratio) / ma.youngs_modulus + compliance_b);
  c.g_star = 1.0 / ((2 - ma.poisson_ratio) / ma.shear_modulus() + shear_b);
  const PairProperties pair = pair_properties(m, a, b, pairs_);
  c.friction = pair.friction;
  c.damping = damping_for(pair.restitution);
  c.tangential_factor = tangential_factor_;
  c.rolling_friction = pair.rolling_friction;
  return c;
}

void HertzMindlin::initialize(const SimulationState& state) {
  const auto& m = state.materials;
  table_.resize(m.size());
  for (std::size_t a = 0; a < m.size(); ++a)
    for (std::size_t b = 0; b < m.size(); ++b) {
      const auto ia = static_cast<std::int32_t>(a), ib = static_cast<std::int32_t>(b);
      table_.at(a, b) = coefficients(m, ia, ib, false);
      table_.rigid_wall(a, b) = coefficients(m, ia, ib, true);
    }
}

void HertzMindlin::check(const SimulationState& state) const {
  const auto& m = state.materials;
  for (std::size_t a = 0; a < m.size(); ++a)
    if (!m[static_cast<std::int32_t>(a)].has_elasticity())
      throw ParameterError({"/materials/" + m[static_cast<std::int32_t>(a)].name,
                            "hertz_mindlin takes its stiffness from the materials, and this one has no youngs_modulus",
                            {"give it youngs_modulus and poisson_ratio"}});
  if (damping_ != DampingForm::restitution) return;  // tsuji and mfix have a finite alpha at e = 0
  for (std::size_t a = 0; a < m.size(); ++a)
    for (std::size_t b = a; b < m.size(); ++b) {
      const double e = pair_properties(m, static_cast<std::int32_t>(a), static_cast<std::int32_t>(b), pairs_).restitution;
      if (e >= min_true_restitution) continue;
      throw ParameterError({pointer_ + "/damping",
                            fmt::format("the contacts of {} and {} have restitution {}, below the {} that the "
                                        "'restitution' damping form reaches",
                                        m[static_cast<std::int32_t>(a)].name, m[static_cast<std::int32_t>(b)].name, e,
                                        min_true_restitution),
                            {"raise the restitution (of the materials or in /contact/pairs)",
                             "or choose \"damping\": \"tsuji\" or \"mfix\", or linear_spring_dashpot, which allow 0"}});
    }
}

void HertzMindlin::add_forces(ContactView& view) {
  add_contact_forces(view, table_, rolling_, scratch_, [](const ContactInput& in, const Coefficients& c, double* history) {
    return hertz_mindlin(in, c, history);
  });
}

}  // namespace quicksand::contact
