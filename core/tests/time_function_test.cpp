#include "quicksand/time_function.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "quicksand/errors.hpp"

namespace quicksand {
namespace {

using nlohmann::json;

TEST(TimeFunction, StepIsBeforeUntilAtAndAfterFromAtOn) {
  // Exact values: a step holds two constants, no arithmetic.
  const auto f = TimeFunction::from_json(
      json{{"type", "step"}, {"before", 100.0}, {"after", 1000.0}, {"at", 0.5}}, "/p");
  EXPECT_EQ(f(0.0), 100.0);
  EXPECT_EQ(f(0.5 - 1e-12), 100.0);
  EXPECT_EQ(f(0.5), 1000.0);  // at `at` itself: after (a load applied at t = 0 is there at t = 0)
  EXPECT_EQ(f(0.75), 1000.0);
  EXPECT_EQ(f(1e6), 1000.0);
  const auto load = TimeFunction::step(0.0, 2500.0, 0.0);
  EXPECT_EQ(load(0.0), 2500.0);
  EXPECT_EQ(load(1e-6), 2500.0);
}

TEST(TimeFunction, OtherFormsKeepTheirValuesAtTheirPoints) {
  // Checking the last point first (for the step) changes no continuous form.
  const auto ramp = TimeFunction::ramp(10.0, 2.0, 1.0);
  EXPECT_EQ(ramp(0.5), 10.0);
  EXPECT_EQ(ramp(1.0), 10.0);
  EXPECT_DOUBLE_EQ(ramp(3.0), 14.0);
  const auto table = TimeFunction::table({{0.0, 0.0}, {1.0, 5.0}, {2.0, 1.0}});
  EXPECT_EQ(table(1.0), 5.0);
  EXPECT_EQ(table(2.0), 1.0);
  EXPECT_DOUBLE_EQ(table(1.5), 3.0);
  EXPECT_EQ(TimeFunction::constant(7.0)(0.0), 7.0);
}

TEST(TimeFunction, StepWithoutAfterIsAnErrorAtItsPointer) {
  try {
    (void)TimeFunction::from_json(json{{"type", "step"}, {"before", 0.0}, {"at", 1.0}},
                                  "/base_pressure");
    FAIL() << "no error";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.diagnostic().pointer, "/base_pressure");
    EXPECT_NE(std::string(e.what()).find("\"after\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace quicksand
