#pragma once
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "quicksand/interfaces/analysis_probe.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::probes {

/// Writes the state of chosen particles at each sample (schemas/probe/particle_trace.schema.json).
class ParticleTrace final : public AnalysisProbe {
 public:
  explicit ParticleTrace(Parameters& params);
  void initialize(const SimulationState& state, const RunContext& run) override;
  void sample(const SimulationState& state) override;
  void finalize() override;

 private:
  std::vector<std::uint64_t> tags_;
  std::string file_name_;
  std::ostream* out_ = nullptr;  // owned by the run's OutputFiles
};

}  // namespace quicksand::probes
