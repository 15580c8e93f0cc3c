// The shear cell's controllers through the CLI: the normal-stress servo settles a step in its
// target without overshoot; a plate under a shear stress it cannot carry slips and the run
// stops on its speed; a stage started from another run's checkpoint carries the layer over with
// time starting at 0. (controller.pore_pressure is tested in fluid_test.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TEST(Servo, AStepInTheTargetSettlesWithoutOvershoot) {
  const json step = {{"type", "table"}, {"points", {{0.004, 10000}, {0.004001, 20000}}}};
  TempDir dir("shear");
  const auto out = run_case(dir, "servo", stack_case(0.012, json::array({servo(step)})));
  const Csv csv(out / "shear.csv");
  const auto t = csv.column("time_s"), sigma = csv.column("sigma_n_Pa");
  double before = 0, peak = 0, last = 0;
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    if (t[r] > 0.003 && t[r] < 0.004) before = std::max(before, std::abs(sigma[r] - 10000));
    if (t[r] > 0.004) peak = std::max(peak, sigma[r]), last = sigma[r];
  }
  // Measured: held at 10 kPa to 1 Pa, the step settled 0.8 ms later, never above 20 kPa + 1 Pa.
  EXPECT_LT(before, 100) << "the first target is held within 1 %";
  EXPECT_LT(peak, 20000 * 1.01) << "overshoot";
  EXPECT_NEAR(last, 20000, 200);
}

TEST(ShearStress, AStressTheLayerCannotCarryMakesItSlipAndTheRunStops) {
  // A frictionless stack carries no shear: under 1 kPa the top plate accelerates along x and the
  // run stops when it passes 0.05 m/s, long before its duration.
  json c = stack_case(0.05, {servo({{"type", "constant"}, {"value", 10000}}),
                             {{"type", "shear_stress"}, {"plate", "top"}, {"stress", {{"type", "constant"}, {"value", 1000}}}}});
  c["materials"]["glass"]["friction"] = 0.0;
  c["run"]["stop"] = {{"plate", "top"}, {"plate_speed", 0.05}};
  TempDir dir("shear");
  const auto out = run_case(dir, "slip", c);
  const auto resolved = json::parse(read_file(out / "resolved.json"));
  EXPECT_EQ(resolved["provenance"]["derived"]["stop_reason"], "plate speed");
  EXPECT_LT(resolved["provenance"]["derived"]["end_time_s"].get<double>(), 0.05);
}

TEST(ShearStress, AHoldEndsOnceTheCreepHasSettled) {
  // The top plate on a frozen stack (mu = 0.5 under 10 kPa carries 1 kPa): consolidated for 2 ms,
  // then loaded along x; after the contacts' elastic response the plate stops, and the run ends
  // on /run/stop/plate_speed_below (checked every 100 steps from 3 ms on).
  json c = stack_case(0.05, {servo({{"type", "constant"}, {"value", 10000}}),
                             {{"type", "shear_stress"}, {"plate", "top"},
                              {"stress", {{"type", "table"}, {"points", {{0.002, 0}, {0.0025, 1000}}}}}}});
  c["sources"][0]["frozen"] = true;
  c["run"]["stop"] = {{"plate", "top"}, {"plate_speed_below", 1e-4}, {"after", 0.003}};
  TempDir dir("shear");
  const auto out = run_case(dir, "hold", c);
  const auto resolved = json::parse(read_file(out / "resolved.json"));
  EXPECT_EQ(resolved["provenance"]["derived"]["stop_reason"], "creep settled");
  EXPECT_LT(resolved["provenance"]["derived"]["end_time_s"].get<double>(), 0.01);
  const Csv csv(out / "shear.csv");
  EXPECT_LT(std::abs(csv.column("shear_displacement_m").back()), 1e-5) << "the layer carried the stress";
}

TEST(Stage, AStageFromAnotherRunsCheckpointCarriesTheLayerOver) {
  TempDir dir("shear");
  json first = stack_case(0.004, json::array({servo({{"type", "constant"}, {"value", 10000}})}));
  first["run"]["checkpoint"] = {{"at_end", true}};
  const auto one = run_case(dir, "one", first);
  fs::path checkpoint;
  for (const auto& e : fs::directory_iterator(one / "checkpoints")) checkpoint = e.path();
  // The second stage: no sources, the top plate now sheared at 1 mm/s; time starts at 0 with the
  // layer already at 10 kPa.
  json second = stack_case(0.001, {servo({{"type", "constant"}, {"value", 10000}}),
                                    {{"type", "shear_velocity"}, {"plate", "top"}, {"velocity", {{"type", "constant"}, {"value", 0.001}}}}});
  second.erase("sources");
  dir.write("two.json", second);
  const auto o = run_shell(cli() + " run two.json --output two --from " + checkpoint.string() + " --reset shear", dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const Csv csv(dir.path() / "two" / "shear.csv");
  EXPECT_EQ(csv.column("time_s").front(), 0.0);
  EXPECT_NEAR(csv.column("sigma_n_Pa").front(), 10000, 100) << "the consolidated layer carried over";
  EXPECT_NEAR(csv.column("shear_displacement_m").back(), 0.001 * 0.001, 2e-8);
  // The smaller stage checkpoint (no ghosts, forces or empty contacts) starts the same stage:
  // the two runs end bitwise equal.
  json again = second;
  again["run"]["checkpoint"] = {{"at_end", true}};
  dir.write("again.json", again);
  first["run"]["checkpoint"] = {{"at_end", true}, {"stage_at_end", true}};
  const auto one_more = run_case(dir, "one_more", first);
  const fs::path stage = one_more / "checkpoints" / "stage.qsc";
  ASSERT_TRUE(fs::exists(stage));
  EXPECT_LT(fs::file_size(stage), fs::file_size(checkpoint));
  for (const auto& [name, from] : {std::pair{std::string("full"), checkpoint}, std::pair{std::string("small"), stage}}) {
    const auto r = run_shell(cli() + " run again.json --output " + name + " --from " + from.string(), dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  fs::path end;
  for (const auto& e : fs::directory_iterator(dir.path() / "full" / "checkpoints")) end = e.path().filename();
  EXPECT_TRUE(read_file(dir.path() / "full" / "checkpoints" / end) == read_file(dir.path() / "small" / "checkpoints" / end));
  // A stage refuses a case that still has sources.
  dir.write("three.json", stack_case(0.001, json::array()));
  const auto refused = run_shell(cli() + " run three.json --from " + checkpoint.string(), dir.path());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("a stage started from a checkpoint takes its particles from it"), std::string::npos) << refused.err;
}

}  // namespace
}  // namespace quicksand::test
