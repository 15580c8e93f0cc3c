#pragma once
#include <fstream>
#include <string>
#include <vector>

#include "quicksand/interfaces/writer.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::io {

/// A time series of the fluid at the bounds and at requested heights, as CSV (MFIX's monitors,
/// CFDEM's probes): the excess pressure on the base and top surfaces as the solver defines them,
/// the layer-mean excess pressure at each requested height (linear between the base surface,
/// the layer centres and the top surface), and the fluid volume flux (m^3/s, upward positive,
/// relative to the solid) with its superficial (Darcy) velocity (m/s) through the base, the top
/// and the horizontal cell face nearest each requested flux height
/// (schemas/writer/fluid_monitor.schema.json; the measures are core/src/fluid/fluid_measures.cpp).
class FluidMonitorWriter final : public Writer {
 public:
  explicit FluidMonitorWriter(Parameters& params);
  void check(const SimulationState& state) const override;
  void initialize(const SimulationState& state, const RunContext& run) override;
  void write(const SimulationState& state) override;
  void finalize(const SimulationState&) override { out_ = nullptr; }  // the run closes its files

 private:
  std::string file_;
  std::vector<double> pressure_heights_, flux_heights_;  // m
  std::ostream* out_ = nullptr;  // owned by the run's OutputFiles
};

}  // namespace quicksand::io
