#pragma once
#include <fstream>
#include <string>

#include "quicksand/interfaces/analysis_probe.hpp"
#include "quicksand/parameters.hpp"

namespace template_plugin {

/// Energy of the free particles, J (the kernel is a stateless function the tests can call).
struct Energy {
  double kinetic_translational = 0;  ///< sum 1/2 m v.v
  double kinetic_rotational = 0;     ///< sum 1/2 I w.w
  double potential = 0;              ///< sum -m g.x (zero at the origin)
  double total() const { return kinetic_translational + kinetic_rotational + potential; }
};

/// Sums the energy of the free particles of `state`.
Energy energy_of(const quicksand::SimulationState& state);

/// A worked example of a third-party analysis probe: writes the energy budget to a CSV file.
class TemplateEnergy final : public quicksand::AnalysisProbe {
 public:
  explicit TemplateEnergy(quicksand::Parameters& params);
  void initialize(const quicksand::SimulationState& state, const quicksand::RunContext& run) override;
  void sample(const quicksand::SimulationState& state) override;
  void finalize() override;

 private:
  std::string file_name_;
  std::ostream* out_ = nullptr;  // owned by the run's OutputFiles
};

}  // namespace template_plugin
