#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "quicksand/interfaces/writer.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::io {

/// Particles (and contacts, as lines: force chains) as VTK XML PolyData, and the fluid grid as
/// a StructuredGrid, with ParaView collections (schemas/writer/vtk.schema.json).
class VtkWriter final : public Writer {
 public:
  explicit VtkWriter(Parameters& params);
  void initialize(const SimulationState& state, const RunContext& run) override;
  void write(const SimulationState& state) override;
  void finalize(const SimulationState&) override {}

 private:
  void write_particles(const SimulationState& state, const std::string& file) const;
  void write_contacts(const SimulationState& state, const std::string& file) const;
  void write_fluid(const SimulationState& state, const std::string& file) const;
  void write_collections() const;

  bool contacts_;
  bool fluid_;
  std::string folder_;
  io::OutputFiles* files_ = nullptr;  // the run's: each file is written whole through it
  std::vector<double> times_;
  std::vector<std::string> particle_files_, contact_files_, fluid_files_;
};

}  // namespace quicksand::io
