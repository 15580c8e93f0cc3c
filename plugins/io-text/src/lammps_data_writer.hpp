#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "quicksand/interfaces/writer.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::io {

/// The free particles as a LAMMPS data file (schemas/writer/lammps_data.schema.json).
class LammpsDataWriter final : public Writer {
 public:
  explicit LammpsDataWriter(Parameters& params);
  void initialize(const SimulationState& state, const RunContext& run) override;
  void write(const SimulationState& state) override;
  void finalize(const SimulationState& state) override;

 private:
  std::string file_;
  bool at_end_;
  bool zero_velocities_;
  std::optional<double> keep_below_;
  io::OutputFiles* files_ = nullptr;  // the run's
};

}  // namespace quicksand::io
