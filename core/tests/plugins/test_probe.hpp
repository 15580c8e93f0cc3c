#pragma once
#include "quicksand/interfaces/analysis_probe.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::test {

/// Counts its samples; `scale` is read so the schema-key test sees it used.
class TestProbe final : public AnalysisProbe {
 public:
  explicit TestProbe(Parameters& p) : scale_(p.number("scale")) {}
  void initialize(const SimulationState&, const RunContext&) override {}
  void sample(const SimulationState&) override { ++samples_; }
  void finalize() override {}
  double scale() const { return scale_; }
  int samples() const { return samples_; }

 private:
  double scale_;
  int samples_ = 0;
};

}  // namespace quicksand::test
