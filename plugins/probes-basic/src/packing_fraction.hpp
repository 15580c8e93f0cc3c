#pragma once
#include <array>
#include <fstream>
#include <string>

#include "quicksand/interfaces/analysis_probe.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::probes {

/// Solid fraction of a box counted by centres (schemas/probe/packing_fraction.schema.json).
class PackingFraction final : public AnalysisProbe {
 public:
  explicit PackingFraction(Parameters& params);
  void initialize(const SimulationState& state, const RunContext& run) override;
  void sample(const SimulationState& state) override;
  void finalize() override;

 private:
  std::array<double, 3> lower_{}, upper_{};
  std::string file_name_;
  std::ostream* out_ = nullptr;  // owned by the run's OutputFiles
};

/// Volume of the spheres of `p` whose centres (wrapped into the periodic `domain`) lie in
/// [lower, upper], divided by the box volume.
double packing_fraction(const ParticleArrays& p, const Box& domain, const std::array<double, 3>& lower,
                        const std::array<double, 3>& upper);

}  // namespace quicksand::probes
