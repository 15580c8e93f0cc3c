#pragma once
#include <string>
#include <vector>

#include "gravity_schedule.hpp"
#include "quicksand/interfaces/boundary_controller.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::controllers {

/// Sets one material's friction from a schedule (schemas/controller/friction_schedule.schema.json).
class FrictionSchedule final : public BoundaryController {
 public:
  /// Refuses points that are not in increasing time.
  explicit FrictionSchedule(Parameters& params);
  void initialize(SimulationState& state, const RunContext& run) override;
  void apply(SimulationState& state) override;

 private:
  std::string material_;
  std::int32_t index_ = 0;
  std::vector<SchedulePoint> points_;  // friction in value[0]
};

}  // namespace quicksand::controllers
