#pragma once
#include <ostream>
#include <string>

#include "quicksand/interfaces/analysis_probe.hpp"
#include "quicksand/parameters.hpp"

namespace example_probe {

/// Writes the mean and largest speed of the free particles at each sample
/// (schemas/probe/mean_speed.schema.json). A measurement, not a closure: it cites nothing.
class MeanSpeed final : public quicksand::AnalysisProbe {
 public:
  /// Reads file.
  explicit MeanSpeed(quicksand::Parameters& params);
  /// Opens the series time_s,mean_speed_m_per_s,max_speed_m_per_s.
  void initialize(const quicksand::SimulationState& state,
                  const quicksand::RunContext& run) override;
  /// Appends one row for state.step.time.
  void sample(const quicksand::SimulationState& state) override;
  void finalize() override;

 private:
  std::string file_name_;
  std::ostream* out_ = nullptr;  // owned by the run's OutputFiles
};

}  // namespace example_probe
