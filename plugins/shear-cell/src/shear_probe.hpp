#pragma once
#include <fstream>
#include <optional>
#include <string>

#include "failure_window_log.hpp"
#include "friction_drop.hpp"
#include "quicksand/interfaces/analysis_probe.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::shear {

/// What every shear run reports (docs/conventions.md, shear-cell quantities), as CSV at its
/// interval: tau, sigma_n, sigma'_c, pore pressure at the base, layer mean and top, mu_app and
/// mu_c, plate velocity, layer thickness, shear displacement and strain, eps_v, kinetic energy,
/// contact count, bulk porosity; and the failure onset (failure.json): the first friction drop,
/// the slip onset (the plate faster than slip_speed along x) and every failure window
/// (failure_windows.hpp), whose news it publishes through the run's events for snapshot
/// triggers. schemas/probe/shear.schema.json.
class ShearProbe final : public AnalysisProbe {
 public:
  explicit ShearProbe(Parameters& params);
  /// Refuses an unknown plate or bottom plate.
  void check(const SimulationState& state) const override;
  void initialize(const SimulationState& state, const RunContext& run) override;
  void sample(const SimulationState& state) override;
  void finalize() override;
  void save(io::BinaryWriter& out) const override;
  void restore(io::BinaryReader& in) override;
  bool publishes_failure_windows() const override { return true; }

 private:
  void write_failure() const;
  void publish(double time, bool restored) const;  // the failure news of the sample at `time` (s)

  std::string top_name_, bottom_name_, pressure_choice_, file_;
  std::size_t top_ = 0;
  std::optional<std::size_t> bottom_;
  FrictionDropDetector detector_;
  FailureWindowLog windows_;
  double slip_speed_;
  double after_;  // s: no onset is detected before
  struct SlipOnset {
    double time, pressure, friction;
  };
  std::optional<SlipOnset> slip_;
  double h0_ = 0, x0_ = 0;
  bool first_ = true;
  std::ostream* out_ = nullptr;  // owned by the run's OutputFiles
  io::OutputFiles* files_ = nullptr;  // the run's: failure.json is written whole through it
  RunEvents* events_ = nullptr;       // the run's: where the failure news goes (may be null)
};

}  // namespace quicksand::shear
