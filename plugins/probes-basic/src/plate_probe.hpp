#pragma once
#include <fstream>
#include <string>

#include "quicksand/interfaces/analysis_probe.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::probes {

/// Motion and contact force of every rigid plate (schemas/probe/plates.schema.json).
class PlateProbe final : public AnalysisProbe {
 public:
  explicit PlateProbe(Parameters& params);
  void initialize(const SimulationState& state, const RunContext& run) override;
  void sample(const SimulationState& state) override;
  void finalize() override;

 private:
  std::string file_name_;
  std::ostream* out_ = nullptr;  // owned by the run's OutputFiles
};

}  // namespace quicksand::probes
