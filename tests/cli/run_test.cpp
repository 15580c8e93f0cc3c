// Runs through the CLI: the default example's physics, resolved.json round trip, the output
// folder rules, and a run that blows up keeping what it wrote.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "cli_support.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using ::testing::HasSubstr;

struct EnergyRow {
  double t, kinetic, rotational, potential, total;
};

std::vector<EnergyRow> read_energy(const fs::path& file) {
  std::istringstream in(read_file(file));
  std::string line;
  std::getline(in, line);  // header
  std::vector<EnergyRow> rows;
  while (std::getline(in, line)) {
    EnergyRow r{};
    char c;
    std::istringstream s(line);
    s >> r.t >> c >> r.kinetic >> c >> r.rotational >> c >> r.potential >> c >> r.total;
    rows.push_back(r);
  }
  return rows;
}

TEST(Run, DefaultExampleFallsFreelyAndConservesEnergy) {
  TempDir dir("run");
  const auto o = run_shell(cli() + " run " QUICKSAND_EXAMPLES_DIR "/free_fall.json --output out", dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  for (const char* f : {"resolved.json", "run.log", "timing.txt", "energy.csv"})
    EXPECT_TRUE(fs::exists(dir.path() / "out" / f)) << f;
  const auto rows = read_energy(dir.path() / "out/energy.csv");
  ASSERT_EQ(rows.size(), 11u);  // t = 0 and every 5 ms to 50 ms
  // 1000 spheres, d = 1 mm, rho = 2500: M = 1000 rho pi d^3 / 6. Starting from rest under constant
  // gravity, E_k(t) = M (g t)^2 / 2. Velocity Verlet is exact for constant acceleration, so only
  // rounding separates them (relative 1e-9 allows ~1e4 steps of accumulated ulps).
  const double mass = 1000 * 2500 * M_PI * 1e-9 / 6, g = 9.81;
  for (const auto& r : rows) {
    EXPECT_NEAR(r.kinetic, 0.5 * mass * g * g * r.t * r.t, 1e-9 * mass * g * g * 0.05 * 0.05) << r.t;
    EXPECT_NEAR(r.total, rows[0].total, 1e-10 * rows[0].total) << r.t;  // energy conserved
    EXPECT_EQ(r.rotational, 0.0);
  }
  EXPECT_NEAR(rows.back().t, 0.05, 2.7e-6);  // the last sample is within one DEM step of the end
  EXPECT_THAT(read_file(dir.path() / "out/timing.txt"), HasSubstr("integration"));
}

TEST(Run, ResolvedJsonRoundTrips) {
  TempDir dir("run");
  dir.write("case.json", small_case());
  ASSERT_EQ(run_shell(cli() + " run case.json --output first", dir.path()).exit_code, 0);
  const auto first = json::parse(read_file(dir.path() / "first/resolved.json"));
  EXPECT_EQ(first["run"]["dem"]["rayleigh_fraction"], 0.2);          // defaults filled in
  EXPECT_EQ(first["materials"]["glass"]["friction"], 0.5);
  EXPECT_EQ(first["probes"][0]["file"], "energy.csv");
  EXPECT_EQ(first["provenance"]["status"], "completed");
  EXPECT_EQ(first["provenance"]["models"][0]["plugin"], "sources_basic");
  const auto o = run_shell(cli() + " run first/resolved.json --output second", dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  auto second = json::parse(read_file(dir.path() / "second/resolved.json"));
  EXPECT_EQ(read_file(dir.path() / "first/energy.csv"), read_file(dir.path() / "second/energy.csv"));
  auto a = first, b = second;
  a.erase("provenance");
  b.erase("provenance");
  EXPECT_EQ(a, b);
  EXPECT_EQ(first["provenance"]["derived"], second["provenance"]["derived"]);
}

TEST(Run, RefusesToOverwriteAnOutputFolderUnlessAsked) {
  TempDir dir("run");
  dir.write("case.json", small_case());
  ASSERT_EQ(run_shell(cli() + " run case.json", dir.path()).exit_code, 0);
  const auto again = run_shell(cli() + " run case.json", dir.path());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_EQ(again.err,
            "config error: --output case_output at /\n"
            "  the output folder already exists\n"
            "  choose another with --output, or pass --overwrite to replace it\n");
  EXPECT_EQ(run_shell(cli() + " run case.json --overwrite", dir.path()).exit_code, 0);
  // A folder that is not a run's output is never removed.
  fs::create_directories(dir.path() / "precious");
  std::ofstream(dir.path() / "precious/thesis.tex") << "x";
  const auto refused = run_shell(cli() + " run case.json --output precious --overwrite", dir.path());
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_TRUE(fs::exists(dir.path() / "precious/thesis.tex"));
}

TEST(Run, ABlownUpRunStopsWithADiagnosticAndKeepsWhatItWrote) {
  TempDir dir("run");
  dir.write("case.json", small_case());
  // Gravity of 1e4 m/s^2 and a step of 0.1 s: after one step the 1 mm spheres move at 1e3 m/s,
  // 2e5 radii a step. (A non-finite state can no longer be reached through bounded inputs; the
  // schemas refuse the time step of 1e300 s this test used.)
  const auto o = run_shell(cli() + " run case.json --set /run/dem/time_step=0.1 --set /run/duration=1"
                                   " --set '/run/gravity=[0,0,-1e4]' --set /run/check/every_steps=1",
                           dir.path());
  EXPECT_EQ(o.exit_code, 3);
  EXPECT_THAT(o.err, HasSubstr("run stopped: particle 0 moves 2e+05 radii in one DEM step, more than "
                               "/run/check/max_travel_per_step = 1, at t = 0.1 s (DEM step 1)"));
  const fs::path out = dir.path() / "case_output";
  const auto resolved = json::parse(read_file(out / "resolved.json"));
  EXPECT_EQ(resolved["provenance"]["status"], "diverged");
  EXPECT_THAT(read_file(out / "run.log"), HasSubstr("radii in one DEM step"));
  EXPECT_EQ(read_energy(out / "energy.csv").size(), 1u);  // the sample at t = 0 was kept
  EXPECT_TRUE(fs::exists(out / "timing.txt"));
}

TEST(Run, DescribeShowsDefaultsUnitsRangesAndDescriptions) {
  TempDir dir("run");
  const auto o = run_shell(cli() + " describe source.lattice", dir.path());
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_THAT(o.out, HasSubstr("source.lattice: particle source"));
  EXPECT_THAT(o.out, HasSubstr("plugin \"sources_basic\""));
  EXPECT_THAT(o.out, HasSubstr("diameter"));
  EXPECT_THAT(o.out, HasSubstr("a number > 0 and <= 10000 [m]"));
  EXPECT_THAT(o.out, HasSubstr("[0,0,0]"));
  const auto bad = run_shell(cli() + " describe source.latice", dir.path());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("did you mean \"lattice\"?"));
}

TEST(Run, HelpIsAvailableEverywhere) {
  TempDir dir("run");
  for (const char* command : {"", "run ", "validate ", "plugins ", "describe ", "schema ", "figures "}) {
    const auto o = run_shell(cli() + " " + command + "--help", dir.path());
    EXPECT_EQ(o.exit_code, 0) << command;
    EXPECT_THAT(o.out, HasSubstr("usage: quicksand")) << command;
  }
}

}  // namespace
}  // namespace quicksand::test
