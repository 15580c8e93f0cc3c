#pragma once
#include <fstream>
#include <string>

#include "quicksand/interfaces/writer.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::io {

/// Per-height profiles of the fluid grid as CSV, one row per cell layer and sample: layer means
/// of the excess pressure, porosity, permeability, solid and fluid vertical velocity and the
/// superficial (Darcy) velocity relative to the solid, darcy_velocity_z() (schemas/writer/fluid_profiles.schema.json). Kozeny-Carman profiles of the paper's kind.
class FluidProfilesWriter final : public Writer {
 public:
  explicit FluidProfilesWriter(Parameters& params);
  void check(const SimulationState& state) const override;
  void initialize(const SimulationState& state, const RunContext& run) override;
  void write(const SimulationState& state) override;
  void finalize(const SimulationState&) override { out_ = nullptr; }  // the run closes its files

 private:
  std::string file_;
  std::ostream* out_ = nullptr;  // owned by the run's OutputFiles
};

}  // namespace quicksand::io
