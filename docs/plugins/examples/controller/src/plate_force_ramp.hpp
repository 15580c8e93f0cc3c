#pragma once
#include <array>
#include <cstddef>
#include <string>

#include "quicksand/interfaces/boundary_controller.hpp"
#include "quicksand/parameters.hpp"

namespace example_controller {

/// Ramps a plate's external force linearly to a final value and holds it
/// (schemas/controller/plate_force_ramp.schema.json). A load schedule, not a closure: it cites
/// nothing.
class PlateForceRamp final : public quicksand::BoundaryController {
 public:
  /// Reads plate, force (N) and ramp_time (s).
  explicit PlateForceRamp(quicksand::Parameters& params);
  /// Refuses a plate the case does not define (ParameterError at /plate).
  void check(const quicksand::SimulationState& state) const override;
  /// Finds the plate and sets its force for t = state.step.time.
  void initialize(quicksand::SimulationState& state, const quicksand::RunContext& run) override;
  /// Sets the plate's external_force to F(state.step.time).
  void apply(quicksand::SimulationState& state) override;

 private:
  std::string plate_;
  std::array<double, 3> force_;  ///< N
  double ramp_time_;             ///< s
  std::size_t index_ = 0;        ///< the plate's index, found in initialize()
};

}  // namespace example_controller
