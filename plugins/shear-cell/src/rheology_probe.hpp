#pragma once
#include <optional>
#include <ostream>
#include <string>

#include "quicksand/interfaces/analysis_probe.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::shear {

/// The layer's rheology numbers per sample as CSV: the plate shear rate gamma_dot = V / H
/// (V the top plate's x velocity relative to the bottom plate's), the particle pressure P' =
/// sigma'_c of probe.shear, mu_app, the viscous number I_v (Boyer et al. 2011), the inertial
/// number I, the Stokes number and the bulk porosity. Definitions in
/// docs/plugins/probe/rheology.md; schemas/probe/rheology.schema.json.
class RheologyProbe final : public AnalysisProbe {
 public:
  explicit RheologyProbe(Parameters& params);
  /// Refuses an unknown plate, and no viscosity (no fluid and no /viscosity).
  void check(const SimulationState& state) const override;
  void initialize(const SimulationState& state, const RunContext& run) override;
  void sample(const SimulationState& state) override;
  void finalize() override { out_ = nullptr; }

 private:
  std::string top_name_, bottom_name_, pressure_choice_, file_;
  std::size_t top_ = 0;
  std::optional<std::size_t> bottom_;
  std::optional<double> viscosity_, diameter_;
  double eta_ = 0, d_ = 0, rho_ = 0;  // Pa s, m, kg/m^3: fixed at initialize
  std::ostream* out_ = nullptr;       // owned by the run's OutputFiles
};

}  // namespace quicksand::shear
