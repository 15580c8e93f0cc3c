#pragma once
#include <array>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "contact_sample.hpp"
#include "quicksand/interfaces/analysis_probe.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::probes {

/// The Love-Weber average stress of a region (schemas/probe/stress.schema.json): the layer
/// between two plates, a box, or the whole domain; compression positive (docs/conventions.md).
/// Definitions: docs/plugins/probe/stress.md.
class StressProbe final : public AnalysisProbe {
 public:
  explicit StressProbe(Parameters& params);
  /// Refuses an unknown plate or bottom plate.
  void check(const SimulationState& state) const override;
  void initialize(const SimulationState& state, const RunContext& run) override;
  void sample(const SimulationState& state) override;
  void finalize() override;

 private:
  struct Region {
    std::array<double, 3> lower, upper;  // m: the particles whose centres lie inside count
    double volume;                       // m^3
  };
  Region region(const SimulationState& state) const;
  Tensor3 contact_sum(const SimulationState& state, const std::vector<std::uint8_t>& counted,
                      std::size_t& contacts) const;

  std::string top_name_, bottom_name_;
  std::optional<std::size_t> top_, bottom_;
  std::optional<std::array<double, 6>> box_;  // lower, upper
  bool kinetic_;
  std::string file_name_;
  std::ostream* out_ = nullptr;  // owned by the run's OutputFiles
};

}  // namespace quicksand::probes
