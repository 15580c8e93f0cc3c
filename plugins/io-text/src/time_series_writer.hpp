#pragma once
#include <fstream>
#include <string>

#include "quicksand/interfaces/writer.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::io {

/// Whole-system scalars over time as CSV (schemas/writer/time_series.schema.json).
class TimeSeriesWriter final : public Writer {
 public:
  explicit TimeSeriesWriter(Parameters& params);
  void initialize(const SimulationState& state, const RunContext& run) override;
  void write(const SimulationState& state) override;
  void finalize(const SimulationState&) override { out_ = nullptr; }  // the run closes its files

 private:
  std::string file_;
  std::ostream* out_ = nullptr;  // owned by the run's OutputFiles
};

}  // namespace quicksand::io
