// The ETA's estimate of the simulated time a run has left (progress.cpp's simulated_time_left),
// called directly on hand-made states.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "progress.hpp"

namespace quicksand::cli {
namespace {

SimulationState at_time(double t) {
  SimulationState s;
  s.step.time = t;
  return s;
}

TEST(TimeLeft, TheDurationBoundsARunWithoutStopCriteria) {
  const auto left = simulated_time_left(at_time(0.2), 1.0, nlohmann::json::object(), std::nullopt);
  EXPECT_DOUBLE_EQ(left.seconds, 0.8);
  EXPECT_EQ(left.bound, "duration");
  EXPECT_FALSE(left.may_end_sooner);
}

TEST(TimeLeft, ASlipCriterionBoundsItAtThePlatesCurrentSpeed) {
  auto s = at_time(0.2);
  RigidPlate top;
  top.name = "top";
  top.displacement = {0.0005, 0, 0};
  top.velocity = {0.01, 0, 0};
  s.plates.push_back(top);
  const nlohmann::json stop = {{"plate", "top"}, {"slip", 0.002}};
  // 1.5 mm left at 10 mm/s: 0.15 s, sooner than the duration's 0.8 s.
  auto left = simulated_time_left(s, 1.0, stop, std::nullopt);
  EXPECT_NEAR(left.seconds, 0.15, 1e-12);
  EXPECT_EQ(left.bound, "slip at the current speed");
  EXPECT_FALSE(left.may_end_sooner) << "the slip is the only criterion";
  // A plate at rest or moving back cannot reach it: the duration bounds it, and may be beaten.
  s.plates[0].velocity = {-0.01, 0, 0};
  left = simulated_time_left(s, 1.0, stop, std::nullopt);
  EXPECT_EQ(left.bound, "duration");
  EXPECT_TRUE(left.may_end_sooner);
}

TEST(TimeLeft, ABasePressureCriterionBoundsItAtTheObservedRate) {
  auto s = at_time(0.5);
  s.fluid.active = true;
  s.fluid.base_pressure = 1000;
  const nlohmann::json stop = {{"base_pressure", 2680}};
  // 1680 Pa left at 3360 Pa/s: 0.5 s, sooner than the duration's 1.5 s.
  auto left = simulated_time_left(s, 2.0, stop, 3360.0);
  EXPECT_NEAR(left.seconds, 0.5, 1e-12);
  EXPECT_EQ(left.bound, "base pressure at the current rate");
  EXPECT_FALSE(left.may_end_sooner);
  const nlohmann::json two = {{"base_pressure", 2680}, {"plate", "top"}, {"plate_speed", 0.01}};
  EXPECT_TRUE(simulated_time_left(s, 2.0, two, 3360.0).may_end_sooner) << "the plate speed could stop it first";
  // No rate observed yet, or a falling pressure: the duration.
  EXPECT_EQ(simulated_time_left(s, 2.0, stop, std::nullopt).bound, "duration");
  EXPECT_EQ(simulated_time_left(s, 2.0, stop, -10.0).bound, "duration");
}

}  // namespace
}  // namespace quicksand::cli
