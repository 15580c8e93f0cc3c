// The run's console: the thermo-style line (/run/output/console), the final line naming why the
// run ended and where its outputs are, and the ETA's bound.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "cli_support.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

// The console lines of a run.log: each line's fields after "console:", the header first.
std::vector<std::vector<std::string>> console_lines(const std::string& log) {
  std::istringstream in(log);
  std::vector<std::vector<std::string>> lines;
  for (std::string line; std::getline(in, line);) {
    const auto at = line.find("console:");
    if (at == std::string::npos) continue;
    std::istringstream fields(line.substr(at + 8));
    std::vector<std::string> words;
    for (std::string w; fields >> w;) words.push_back(w);
    lines.push_back(words);
  }
  return lines;
}

const std::string free_fall = QUICKSAND_EXAMPLES_DIR "/free_fall.json";

TEST(Console, PrintsTheChosenColumnsEveryIntervalWithTheirValues) {
  TempDir dir("console");
  const auto o = run_shell(cli() + " run " + free_fall +
                               " --output out --set '/run/output/console={\"every\": 0.01, \"columns\": [\"time\", \"step\", \"ke\", \"contacts\"]}'",
                           dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto lines = console_lines(read_file(dir.path() / "out/run.log"));
  ASSERT_EQ(lines.size(), 7u);  // the header, t = 0 and every 10 ms to 50 ms
  EXPECT_EQ(lines[0], (std::vector<std::string>{"time_s", "step", "ke_J", "contacts"}));
  // 1000 free spheres (d = 1 mm, rho = 2500) from rest: E_k = M (g t)^2 / 2 exactly under
  // velocity Verlet; a line falls on the first fluid step at or past each 10 ms, within one DEM
  // step (2.7e-6 s) of it, and prints 6 digits: 1e-5 relative covers both.
  const double mass = 1000 * 2500 * M_PI * 1e-9 / 6, g = 9.81;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const double t = std::stod(lines[k][0]), ke = std::stod(lines[k][2]);
    EXPECT_NEAR(t, 0.01 * static_cast<double>(k - 1), 2.8e-6) << k;
    EXPECT_NEAR(ke, 0.5 * mass * g * g * t * t, 1e-5 * 0.5 * mass * g * g * 0.05 * 0.05) << k;
    EXPECT_EQ(lines[k][3], "0") << "free fall: no contacts";
  }
  EXPECT_EQ(std::stoll(lines[1][1]), 0) << "the first line is the initial state";
}

TEST(Console, IsOffByDefault) {
  TempDir dir("console");
  ASSERT_EQ(run_shell(cli() + " run " + free_fall + " --output out", dir.path()).exit_code, 0);
  EXPECT_TRUE(console_lines(read_file(dir.path() / "out/run.log")).empty());
}

TEST(Console, AColumnNeedingAMissingPlateIsRefusedBeforeTheRun) {
  TempDir dir("console");
  const auto o = run_shell(cli() + " run " + free_fall +
                               " --output out --set '/run/output/console={\"every\": 0.01, \"columns\": [\"time\", \"mu_app\"]}'",
                           dir.path());
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_THAT(o.err + o.out, HasSubstr("/run/output/console/columns/1"));
  EXPECT_THAT(o.err + o.out, HasSubstr("\"mu_app\" reads the plate \"top\""));
  EXPECT_FALSE(fs::exists(dir.path() / "out")) << "nothing written";
}

TEST(Console, TheLastLineSaysWhyTheRunEndedAndWhereItsOutputsAre) {
  TempDir dir("console");
  auto o = run_shell(cli() + " run " + free_fall + " --output out", dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_THAT(read_file(dir.path() / "out/run.log"), HasSubstr("s, reached its duration; output in out"));
  // Free fall from rest reaches 0.1 m/s at t = 0.1 / 9.81 = 10.2 ms, before the 50 ms duration.
  o = run_shell(cli() + " run " + free_fall +
                    " --output early --set '/run/stop={\"particle_speed\": {\"tag\": 0, \"above\": 0.1}}'",
                dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto log = read_file(dir.path() / "early/run.log");
  EXPECT_THAT(log, HasSubstr("stopped by particle speed above; output in early"));
  EXPECT_THAT(log, Not(HasSubstr("reached its duration")));
}

TEST(Console, TheEtaNamesItsBound) {
  TempDir dir("console");
  const auto o = run_shell(cli() + " run " + free_fall +
                               " --output out --set /run/output/progress=log --set /run/output/log_every=1e-9",
                           dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto log = read_file(dir.path() / "out/run.log");
  EXPECT_THAT(log, HasSubstr("ETA "));
  EXPECT_THAT(log, HasSubstr("(duration)")) << "no stop criterion: the duration bounds it";
}

}  // namespace
}  // namespace quicksand::test
