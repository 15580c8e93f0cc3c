// The shear cell's stateless parts: the failure detector and the servo law.
#include <gtest/gtest.h>

#include "friction_drop.hpp"
#include "servo_kernel.hpp"

namespace quicksand::shear {
namespace {

TEST(FrictionDrop, TheFirstDropOfAtLeastTheThresholdFromAMaximum) {
  FrictionDropDetector d(0.01);
  // Rises to 0.40 at t = 3, dips by 0.005 (not enough), rises to 0.42 at t = 6, drops by 0.012.
  const double mu[] = {0.30, 0.35, 0.38, 0.40, 0.395, 0.41, 0.42, 0.415, 0.408, 0.30};
  int fired = -1;
  for (int k = 0; k < 10; ++k)
    if (d.add(k, mu[k], 100.0 * k)) fired = k;
  ASSERT_TRUE(d.onset());
  EXPECT_EQ(fired, 8);  // 0.42 - 0.408 = 0.012 >= 0.01, the first qualifying sample
  EXPECT_DOUBLE_EQ(d.onset()->time, 6);
  EXPECT_DOUBLE_EQ(d.onset()->friction, 0.42);
  EXPECT_DOUBLE_EQ(d.onset()->pressure, 600);  // p_f is the pressure at the maximum
  EXPECT_NEAR(d.onset()->drop, 0.012, 1e-12);
}

TEST(FrictionDrop, EachDropCountsFromItsOwnMaximum) {
  // 0.45, a dip of 0.009 to 0.441, a lower maximum 0.445, then 0.436: 0.014 below the first
  // maximum but only 0.009 below the one it falls from. Not a failure; 0.434 then is (0.011).
  FrictionDropDetector d(0.01);
  const double mu[] = {0.40, 0.45, 0.441, 0.445, 0.436};
  for (int k = 0; k < 5; ++k) EXPECT_FALSE(d.add(k, mu[k], 0)) << k;
  EXPECT_TRUE(d.add(5, 0.434, 0));
  EXPECT_DOUBLE_EQ(d.onset()->friction, 0.445);
  EXPECT_DOUBLE_EQ(d.onset()->time, 3);
}

TEST(FrictionDrop, NoDropNoFailure) {
  FrictionDropDetector d(0.01);
  for (int k = 0; k < 100; ++k) d.add(k, 0.3 + 0.0049 * (k % 2), 0);  // oscillates by less than 0.01
  EXPECT_FALSE(d.onset());
}

TEST(Servo, CorrectsAFractionOfTheErrorPerStepAndIsCapped) {
  // 1000 Pa too much on 1e-4 m^2 against 1e5 N/m: a gain of 0.1 asks for 0.1 x 0.1 N / 1e5 N/m
  // = 1e-7 m of correction per step of 1e-6 s: 0.1 m/s away from the layer.
  EXPECT_NEAR(servo_velocity(1000, 1e5, 1e-4, 0.1, 1e-6, 1.0), 0.1, 1e-15);
  EXPECT_DOUBLE_EQ(servo_velocity(1e9, 1e5, 1e-4, 0.1, 1e-6, 0.05), 0.05);
  EXPECT_DOUBLE_EQ(servo_velocity(-5, 0, 1e-4, 0.1, 1e-6, 0.05), -0.05);  // no contact: approach
}

}  // namespace
}  // namespace quicksand::shear
