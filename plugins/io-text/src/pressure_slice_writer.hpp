#pragma once
#include <ostream>
#include <string>

#include "pressure_slice_kernel.hpp"
#include "quicksand/interfaces/writer.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::io {

/// The fluid's excess pore pressure p and p/E on a vertical x-z section (y-averaged or at
/// mid-y) as long-format CSV, one row per cell of the section and snapshot: the pore-pressure
/// maps of the reference paper's Figs. 2-3, with E a material's Young's modulus
/// (schemas/writer/pressure_slice.schema.json). Takes failure_snapshots like any writer.
class PressureSliceWriter final : public Writer {
 public:
  explicit PressureSliceWriter(Parameters& params);
  /// Refuses a case without a fluid, or a material without youngs_modulus.
  void check(const SimulationState& state) const override;
  void initialize(const SimulationState& state, const RunContext& run) override;
  void write(const SimulationState& state) override;
  void finalize(const SimulationState&) override { out_ = nullptr; }  // the run closes its files

 private:
  double modulus(const SimulationState& state) const;  // E of the material, Pa

  std::string material_, file_;
  SliceKind kind_;
  std::ostream* out_ = nullptr;  // owned by the run's OutputFiles
};

}  // namespace quicksand::io
