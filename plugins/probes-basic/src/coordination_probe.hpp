#pragma once
#include <array>
#include <fstream>
#include <optional>
#include <string>

#include "coordination_kernel.hpp"
#include "quicksand/interfaces/analysis_probe.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::probes {

/// Z and Z_m of the free particles (schemas/probe/coordination.schema.json), after the
/// definitions of docs/conventions.md; Thornton (2000) Geotechnique 50:43 for the variant.
class CoordinationProbe final : public AnalysisProbe {
 public:
  explicit CoordinationProbe(Parameters& params);
  void initialize(const SimulationState& state, const RunContext& run) override;
  void sample(const SimulationState& state) override;
  void finalize() override;

 private:
  struct Box {
    std::array<double, 3> lower, upper;
  };
  bool thornton_;
  std::size_t min_contacts_;
  std::optional<Box> region_;
  std::string file_name_;
  std::ostream* out_ = nullptr;  // owned by the run's OutputFiles
};

}  // namespace quicksand::probes
