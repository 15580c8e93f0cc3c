#pragma once
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "quicksand/state/height_bins.hpp"
#include "layer_profile.hpp"
#include "quicksand/interfaces/analysis_probe.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::shear {

/// Height profiles of the sheared layer as long-format CSV (one row per bin and sample) for
/// (z, t) maps: solid fraction and porosity from exact sphere-slab volumes, the porosity's
/// change since the first sample, mean v_x, rotation and its rate, coordination, the fitted
/// shear and volumetric strain rates and their integrals, cumulative dilatancy, the
/// Kozeny-Carman permeability proxy and, with a fluid, the excess pressure (and p/E). Bins: the
/// fluid grid's layers, or `bins` / `bin_width` of its own. Definitions in
/// docs/plugins/probe/layer_profiles.md; schemas/probe/layer_profiles.schema.json.
class LayerProfilesProbe final : public AnalysisProbe {
 public:
  explicit LayerProfilesProbe(Parameters& params);
  /// Refuses an unknown plate or material, no plate without a fluid, and no bins to use.
  void check(const SimulationState& state) const override;
  void initialize(const SimulationState& state, const RunContext& run) override;
  void sample(const SimulationState& state) override;
  void finalize() override { out_ = nullptr; }
  void save(io::BinaryWriter& out) const override;
  void restore(io::BinaryReader& in) override;

 private:
  HeightBins bins_of(const SimulationState& state) const;
  double layer_shear_strain(const SimulationState& state, double height, bool first);
  std::string header(const SimulationState& state) const;

  std::string top_name_, bottom_name_, material_, file_;
  std::optional<std::size_t> top_, bottom_;
  std::optional<long long> bins_;
  std::optional<double> bin_width_;
  double fit_width_, c_k_;
  double youngs_ = 0;  // Pa, of `material`
  // Running state (checkpointed): the bin count fixed at the first sample, the first sample's
  // porosities and depth-median permeability, and the strain integrals.
  std::size_t count_ = 0;
  std::vector<double> n0_;
  double k_ref_ = 0;
  double x0_ = 0, h0_ = 0;  // m: the plates' relative x displacement and H at the first sample
  StrainHistory history_;
  std::ostream* out_ = nullptr;  // owned by the run's OutputFiles
};

}  // namespace quicksand::shear
