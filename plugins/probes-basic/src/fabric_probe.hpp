#pragma once
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "contact_gather.hpp"
#include "quicksand/interfaces/analysis_probe.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::probes {

/// Fabric anisotropy of the free particles' contact network (schemas/probe/fabric.schema.json):
/// the projected a_c, a_F, a_s of the reference paper (Rothenburg & Bathurst 1989; strong network
/// after Radjai et al. 1998), the 3-D tensors of Ouadfel & Rothenburg (2001) / Guo & Zhao (2013)
/// with the stress-force-fabric estimate beside the contacts' own stress ratio, the strong and
/// weak shares, and angular histograms. Definitions: docs/plugins/probe/fabric.md.
class FabricProbe final : public AnalysisProbe {
 public:
  explicit FabricProbe(Parameters& params);
  void initialize(const SimulationState& state, const RunContext& run) override;
  void sample(const SimulationState& state) override;
  void finalize() override;
  /// The histogram times already written.
  void save(io::BinaryWriter& out) const override;
  void restore(io::BinaryReader& in) override;
  /// The rose histogram can be a failure snapshot (labelled rows of the histogram file).
  bool has_snapshots() const override { return bins_ > 0; }
  void snapshot(const SimulationState& state, const std::string& label) override;

 private:
  bool histogram_due(double time);
  void angles_and_forces(const GatheredContacts& g, std::vector<double>& theta, std::vector<double>& fn) const;
  void write_histogram(double time, const std::string& label, const std::vector<double>& theta, const std::vector<double>& fn,
                       double threshold);

  int u_ = 0, v_ = 2;  // the plane's axes: shear direction and normal
  double z_min_, z_max_;
  double strong_factor_;
  std::size_t bins_;
  std::vector<double> histogram_times_;  // s, ascending; empty: every sample
  std::size_t next_histogram_ = 0;
  std::string file_name_, histogram_name_;
  std::ostream* out_ = nullptr;        // owned by the run's OutputFiles
  std::ostream* histogram_ = nullptr;  // likewise; null when bins_ == 0
};

}  // namespace quicksand::probes
