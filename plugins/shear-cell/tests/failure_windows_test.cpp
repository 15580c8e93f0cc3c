// Failure windows from hand-fed series (docs/plugins/probe/shear.md, "failure.json").
#include <gtest/gtest.h>

#include <sstream>

#include "failure_window_log.hpp"
#include "failure_windows.hpp"
#include "friction_drop.hpp"

namespace quicksand::shear {
namespace {

// Sample k at t = k s, p = 1000 k Pa, |v_x| = 0.001 k m/s except 0.5 m/s at k = 12, porosity
// 0.400 + 0.001 k. mu_app: window A (peak 0.40 at 2, minimum 0.38 at 5), a maximum 0.42 at 7
// whose dip of 0.005 is no failure, window C (peak 0.418 at 9, minimum 0.37 at 13: its drop
// counts from its own maximum, not from 0.42), and D still falling at the end (0.372 at 15 to
// 0.36 at 16).
std::vector<ShearSample> three_windows() {
  const double mu[] = {0.30, 0.35, 0.40, 0.395, 0.385, 0.38, 0.39, 0.42, 0.415,
                       0.418, 0.41, 0.405, 0.39, 0.37, 0.371, 0.372, 0.36};
  std::vector<ShearSample> s;
  for (int k = 0; k < 17; ++k)
    s.push_back({double(k), mu[k], 1000.0 * k, k == 12 ? 0.5 : 0.001 * k, 0.400 + 0.001 * k});
  return s;
}

// The numbers are sums and differences of the decimal inputs: equal to 1e-12 (rounding of the
// inputs, ~1e-16, far below); times, pressures and speeds are copied and compared exactly.
constexpr double rounding = 1e-12;

void expect_window(const FailureWindow& w, double t0, double mu0, double t1, double mu1, double detected, double v,
                   bool closed) {
  EXPECT_DOUBLE_EQ(w.start_time, t0);
  EXPECT_DOUBLE_EQ(w.start_friction, mu0);
  EXPECT_DOUBLE_EQ(w.start_pressure, 1000 * t0);
  EXPECT_DOUBLE_EQ(w.end_time, t1);
  EXPECT_DOUBLE_EQ(w.end_friction, mu1);
  EXPECT_DOUBLE_EQ(w.end_pressure, 1000 * t1);
  EXPECT_DOUBLE_EQ(w.detected_time, detected);
  EXPECT_NEAR(w.drop, mu0 - mu1, rounding);
  EXPECT_DOUBLE_EQ(w.peak_slip_speed, v);
  EXPECT_NEAR(w.porosity_min, 0.400 + 0.001 * t0, rounding);
  EXPECT_NEAR(w.porosity_max, 0.400 + 0.001 * t1, rounding);
  EXPECT_EQ(w.closed, closed);
}

TEST(FailureWindows, EveryWindowFromItsMaximumToTheNextMinimum) {
  const FailureScan scan = scan_failure_windows(three_windows(), 0.01);
  ASSERT_EQ(scan.closed.size(), 2u);
  expect_window(scan.closed[0], 2, 0.40, 5, 0.38, 4, 0.005, true);  // detected at 0.385: 0.015 below
  expect_window(scan.closed[1], 9, 0.418, 13, 0.37, 11, 0.5, true);  // 0.405 is 0.013 below; v peaks at 12
  EXPECT_NEAR(scan.closed[1].drop, 0.048, rounding);
  ASSERT_TRUE(scan.open);
  expect_window(*scan.open, 15, 0.372, 16, 0.36, 16, 0.016, false);
  EXPECT_EQ(scan.keep_from, 15u);
}

TEST(FailureWindows, TheFirstWindowStartsAtTheFirstDropsOnset) {
  const auto s = three_windows();
  FrictionDropDetector d(0.01);
  for (const auto& x : s) d.add(x.time, x.friction, x.pressure);
  const FailureScan scan = scan_failure_windows(s, 0.01);
  ASSERT_TRUE(d.onset());
  EXPECT_DOUBLE_EQ(d.onset()->time, scan.closed[0].start_time);
  EXPECT_DOUBLE_EQ(d.onset()->friction, scan.closed[0].start_friction);
  EXPECT_DOUBLE_EQ(d.onset()->pressure, scan.closed[0].start_pressure);
}

TEST(FailureWindows, AThresholdAboveEveryDropFindsNone) {
  const FailureScan scan = scan_failure_windows(three_windows(), 0.05);  // the largest drop is 0.048
  EXPECT_TRUE(scan.closed.empty());
  EXPECT_FALSE(scan.open);
}

// The log keeps only the samples from the current maximum on, and saves and restores itself
// mid-series: it must report exactly the windows of a scan of the whole series, and say at
// which samples a window opened (4, 11, 16) and closed (6, 14: the rises after the minima).
TEST(FailureWindows, TheLogFedOneSampleAtATimeAndRestoredMidwayFindsTheSame) {
  const auto s = three_windows();
  FailureWindowLog log(0.01);
  std::vector<int> opened, closed;
  for (int k = 0; k < 17; ++k) {
    if (k == 10) {  // a checkpoint inside the ascent of window C
      std::ostringstream bytes;
      io::BinaryWriter out(bytes);
      log.save(out);
      FailureWindowLog resumed(0.01);
      const std::string b = bytes.str();
      io::BinaryReader in(b);
      resumed.restore(in);
      EXPECT_EQ(in.remaining(), 0u);
      log = resumed;
    }
    const auto change = log.add(s[k]);
    if (change.opened) opened.push_back(k);
    if (change.closed) closed.push_back(k);
  }
  EXPECT_EQ(opened, (std::vector<int>{4, 11, 16}));
  EXPECT_EQ(closed, (std::vector<int>{6, 14}));
  const auto all = log.all();
  ASSERT_EQ(all.size(), 3u);
  expect_window(all[0], 2, 0.40, 5, 0.38, 4, 0.005, true);
  expect_window(all[1], 9, 0.418, 13, 0.37, 11, 0.5, true);
  expect_window(all[2], 15, 0.372, 16, 0.36, 16, 0.016, false);
}

}  // namespace
}  // namespace quicksand::shear
