#pragma once
#include <array>
#include <vector>

#include "quicksand/interfaces/boundary_controller.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand::controllers {

/// One point of a piecewise-linear schedule of a vector quantity.
struct SchedulePoint {
  double time;                 ///< s
  std::array<double, 3> value;
};

/// The schedule's value at `t`: linear between points, constant outside them.
std::array<double, 3> interpolate(const std::vector<SchedulePoint>& points, double t);

/// Sets gravity from a schedule every substep (schemas/controller/gravity_schedule.schema.json).
class GravitySchedule final : public BoundaryController {
 public:
  /// Refuses points that are not in increasing time.
  explicit GravitySchedule(Parameters& params);
  void initialize(SimulationState& state, const RunContext& run) override;
  void apply(SimulationState& state) override;

 private:
  std::vector<SchedulePoint> points_;
};

}  // namespace quicksand::controllers
