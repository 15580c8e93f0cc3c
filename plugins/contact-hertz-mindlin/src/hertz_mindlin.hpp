#pragma once
#include <utility>
#include <vector>

#include "contact_forces.hpp"
#include "hertz_mindlin_kernel.hpp"
#include "material_pairs.hpp"
#include "quicksand/interfaces/contact_model.hpp"
#include "quicksand/parameters.hpp"
#include "restitution.hpp"

namespace quicksand::contact {

/// Hertz-Mindlin contacts (schemas/contact/hertz_mindlin.schema.json): Hertz (1882) normal force,
/// Mindlin (1949) no-slip tangential spring with Coulomb cap, dashpots from the restitution
/// (true rebound by default; Tsuji et al. 1992 or MFIX-DEM forms selectable), optional rolling
/// resistance. Pair properties mixed from the two materials (E*, G*; min of mu, e, mu_r), or
/// from the `pairs` table; against a rigid wall E* and G* are the particle's alone.
class HertzMindlin final : public ContactModel {
 public:
  explicit HertzMindlin(Parameters& params);
  std::size_t history_size() const override { return 3; }
  void initialize(const SimulationState& state) override;
  void check(const SimulationState& state) const override;
  void add_forces(ContactView& view) override;

  struct Coefficients : HertzMindlinCoefficients {
    double rolling_friction = 0;
  };

 private:
  double damping_for(double restitution);
  Coefficients coefficients(const MaterialTable& m, std::int32_t a, std::int32_t b, bool rigid_b);

  DampingForm damping_;
  std::vector<std::pair<double, double>> damping_cache_;  // (e, alpha): a schedule re-initializes often
  double tangential_factor_;
  Rolling rolling_;
  std::vector<PairOverride> pairs_;
  std::string pointer_;  ///< where the parameters sit in the case, for messages
  PairTable<Coefficients> table_;
  ContactScratch<Coefficients> scratch_;  ///< the force passes' scratch (per model: no state shared between cases)
};

}  // namespace quicksand::contact
