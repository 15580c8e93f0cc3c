// Failure windows and snapshot triggers through the CLI (docs/plugins/probe/shear.md,
// docs/snapshot_triggers.md), and the pressure slice against the fluid profiles.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <regex>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The top plate (16 spheres of 1 mm, M = 16 x 2500 pi/6 1e-9 kg) on a frozen 4 x 4 x 8 lattice,
// held at sigma_n = 10 kPa by the servo, under tau = 1 kPa from 1.5 ms (mu_app = 0.1). The
// glass's friction falls from 0.5 to 0.05 over 3.0-3.1 ms and comes back over 3.5-3.6 ms: the
// plate slides (the layer can carry only 0.05 sigma_n) and stops again. Probe every 20 us,
// windows only from 2.5 ms on (the servo's start-up transient before).
json controllers() {
  const json points = json::array({{{"time", 0.003}, {"friction", 0.5}}, {{"time", 0.0031}, {"friction", 0.05}},
                                   {{"time", 0.0035}, {"friction", 0.05}}, {{"time", 0.0036}, {"friction", 0.5}}});
  return json::array(
      {{{"type", "servo_normal_stress"}, {"plate", "top"}, {"stress", {{"type", "constant"}, {"value", 10000}}}},
       {{"type", "shear_stress"}, {"plate", "top"}, {"stress", {{"type", "table"}, {"points", {{0.001, 0}, {0.0015, 1000}}}}}},
       {{"type", "friction_schedule"}, {"material", "glass"}, {"points", points}}});
}

json sliding_case() {
  return {{"run", {{"duration", 0.005}, {"gravity", {0, 0, 0}}, {"output", {{"progress", "none"}}},
                   {"checkpoint", {{"every", 0.001}}}}},
          {"domain", {{"lower", {0, 0, 0}}, {"upper", {0.004, 0.004, 0.02}}, {"periodic", {true, true, false}}}},
          {"materials", {{"glass", {{"density", 2500}, {"youngs_modulus", 1e8}, {"poisson_ratio", 0.23}, {"restitution", 0.5}}}}},
          {"sources", {{{"type", "lattice"}, {"material", "glass"}, {"diameter", 1e-3}, {"counts", {4, 4, 8}}, {"frozen", true}}}},
          {"plates", {{{"name", "bottom"}, {"region", {{"lower", {-1, -1, -1}}, {"upper", {1, 1, 1e-3}}}}},
                      {{"name", "top"}, {"region", {{"lower", {-1, -1, 7e-3}}, {"upper", {1, 1, 1}}}}}}},
          {"contact", {{"type", "hertz_mindlin"}}},
          {"controllers", controllers()},
          {"probes", {{{"type", "shear"}, {"plate", "top"}, {"bottom", "bottom"}, {"every", 2e-5}, {"after", 0.0025}}}},
          {"writers", {{{"type", "vtk"}, {"every", 2e-5}, {"failure_snapshots", {{"lead", 2e-4}, {"lag", 2e-4}}}}}}};
}

constexpr double every = 2e-5;  // s, the probe's interval

TEST(FailureWindows, AFrictionDropMakesAWindowWhileThePlateAccelerates) {
  TempDir dir("failure");
  const auto out = run_case(dir, "slide", sliding_case());
  const json f = json::parse(read_file(out / "failure.json"));
  ASSERT_GE(f["windows"].size(), 1u);
  const json& w = f["windows"][0];
  // The window opens where the friction starts to fall (the last maximum of a flat mu_app = 0.1
  // is within one sample of 3.0-3.1 ms) and ends at the last sample before it is restored
  // (3.5 ms), to one probe interval.
  EXPECT_TRUE(w["closed"].get<bool>());
  EXPECT_GE(w["start_time_s"].get<double>(), 0.003 - every);
  EXPECT_LE(w["start_time_s"].get<double>(), 0.0031);
  EXPECT_GE(w["end_time_s"].get<double>(), 0.0035 - every);
  EXPECT_LE(w["end_time_s"].get<double>(), 0.0035 + every);
  EXPECT_NEAR(w["mu_app_start"].get<double>(), 0.1, 1e-6);  // tau / sigma_n with the servo settled to 1e-6
  EXPECT_GE(w["friction_drop"].get<double>(), 0.05);        // from 0.1 to the new cap 0.05 or below
  // The first drop's record is the first window's start.
  EXPECT_DOUBLE_EQ(f["time_s"].get<double>(), w["start_time_s"].get<double>());
  // The plate accelerates through the window: from rest to its peak speed, which Newton bounds:
  // M dv/dt = (tau - tau_c) A with tau_c between 0 and 0.05 sigma_n while sliding, over the
  // 0.4-0.42 ms of sliding: between 500 Pa x 0.4 ms and 1000 Pa x 0.42 ms times A / M.
  const double mass = 16 * 2500 * M_PI / 6 * 1e-9, area = 1.6e-5;
  const Csv csv(out / "shear.csv");
  const auto t = csv.column("time_s"), vx = csv.column("plate_vx_m_s");
  for (std::size_t k = 0; k < t.size(); ++k)
    if (std::abs(t[k] - w["start_time_s"].get<double>()) < 1e-12) {
      EXPECT_LT(std::abs(vx[k]), 1e-6) << "at rest before";
    }
  const double v = w["peak_slip_speed_m_s"].get<double>();
  EXPECT_GT(v, 500 * 4e-4 * area / mass);
  EXPECT_LT(v, 1000 * 4.2e-4 * area / mass);
}

// The pvd collection's time steps, in order.
std::vector<double> collection_times(const fs::path& pvd) {
  std::vector<double> times;
  const std::string text = read_file(pvd);
  const std::regex step("timestep=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), step); it != std::sregex_iterator(); ++it)
    times.push_back(std::stod((*it)[1]));
  return times;
}

TEST(FailureSnapshots, PreDuringAndPostFailureAtTheirStatedTimes) {
  TempDir dir("failure");
  const auto out = run_case(dir, "slide", sliding_case());
  const json w = json::parse(read_file(out / "failure.json"))["windows"][0];
  const json s = json::parse(read_file(out / "failure_snapshots.json"));
  ASSERT_EQ(s["snapshots"].size(), 3u);
  const double dt = dem_time_step(out), start = w["start_time_s"], end = w["end_time_s"];
  const double pre = s["snapshots"][0]["time_s"], during = s["snapshots"][1]["time_s"], post = s["snapshots"][2]["time_s"];
  // pre: the last kept sample at or before start - lead (samples every 20 us, each within a
  // DEM step after its multiple of 20 us); during: the sample that opened the window; post: the
  // first DEM step at or after end + lag.
  EXPECT_LE(pre, start - 2e-4 + 1e-12);
  EXPECT_GT(pre, start - 2e-4 - every - dt);
  EXPECT_DOUBLE_EQ(during, w["detected_time_s"].get<double>());
  EXPECT_GE(post, end + 2e-4 - 1e-12);
  EXPECT_LT(post, end + 2e-4 + dt);
  // Only these three snapshots (regular is false), listed in time order; 9 digits in the pvd.
  const auto times = collection_times(out / "particles.pvd");
  ASSERT_EQ(times.size(), 3u);
  EXPECT_NEAR(times[0], pre, 1e-12);
  EXPECT_NEAR(times[1], during, 1e-12);
  EXPECT_NEAR(times[2], post, 1e-12);
  for (const char* f : {"particles_000000.vtp", "particles_000001.vtp", "particles_000002.vtp"})
    EXPECT_TRUE(fs::exists(out / "vtk" / f)) << f;
}

// A restart from the checkpoint at 2 ms (before the pre-failure target) writes the same windows
// and snapshots as the uninterrupted run; from 4 ms (after the post-failure snapshot) the same
// windows and no snapshot again: the probe's restored windows tell the triggers what was done.
TEST(FailureSnapshots, ARestartBeforeOrAfterTheWindowWritesWhatTheUninterruptedRunDid) {
  TempDir dir("failure");
  const auto whole = run_case(dir, "whole", sliding_case());
  dir.write("case.json", sliding_case());
  const double dt = dem_time_step(whole);
  for (const double at : {0.002, 0.004}) {
    fs::path from;
    for (const auto& e : fs::directory_iterator(whole / "checkpoints"))
      if (std::abs(std::stod(e.path().stem().string().substr(5)) * dt - at) < dt) from = e.path();
    ASSERT_FALSE(from.empty()) << at;
    const std::string name = at < 0.003 ? "from_2ms" : "from_4ms";
    const auto o = run_shell(cli() + " run case.json --output " + name + " --restart " + from.string(), dir.path());
    ASSERT_EQ(o.exit_code, 0) << o.err;
    EXPECT_EQ(json::parse(read_file(dir.path() / name / "failure.json")), json::parse(read_file(whole / "failure.json")));
    if (at < 0.003)
      EXPECT_EQ(json::parse(read_file(dir.path() / name / "failure_snapshots.json")),
                json::parse(read_file(whole / "failure_snapshots.json")));
    else
      EXPECT_FALSE(fs::exists(dir.path() / name / "failure_snapshots.json"));
  }
}

// A trigger on a probe without snapshot outputs, or in a case without a probe that publishes
// failure windows, is refused before the run at the trigger's pointer.
TEST(FailureSnapshots, ACaseTheTriggersCannotServeIsRefused) {
  TempDir dir("failure");
  json c = sliding_case();
  c["probes"][0]["failure_snapshots"] = json::object();
  dir.write("on_probe.json", c);
  auto o = run_shell(cli() + " run on_probe.json", dir.path());
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find("/probes/0/failure_snapshots"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("has no snapshot outputs"), std::string::npos) << o.err;
  c = sliding_case();
  c.erase("probes");
  dir.write("no_source.json", c);
  o = run_shell(cli() + " run no_source.json", dir.path());
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find("/writers/0/failure_snapshots"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("no probe of the case publishes failure windows"), std::string::npos) << o.err;
}

// A frozen 4 x 4 x 10 lattice of 1 mm spheres in 1 mm cells under Darcy flow from a base
// pressure ramped at 1e7 Pa/s: the slice's y-mean, averaged over x, is each layer's mean that
// writer.fluid_profiles writes (both the mean of the layer's 16 cells), and p/E is p / 1e8.
TEST(PressureSlice, EachLayersMeanIsTheFluidProfilesLayerMean) {
  const json c = {
      {"run", {{"duration", 3e-5}, {"dem", {{"time_step", 1e-5}}}, {"gravity", {0, 0, 0}}, {"output", {{"progress", "none"}, {"every", 1e-5}}}}},
      {"domain", {{"lower", {0, 0, 0}}, {"upper", {0.004, 0.004, 0.01}}, {"periodic", {true, true, false}}}},
      {"materials", {{"glass", {{"density", 2500}, {"youngs_modulus", 1e8}, {"poisson_ratio", 0.23}}}}},
      {"sources", {{{"type", "lattice"}, {"material", "glass"}, {"diameter", 1e-3}, {"counts", {4, 4, 10}}, {"frozen", true}}}},
      {"grid", {{"cell_size", 1e-3}, {"bottom", {{"z", 0}}}, {"top", {{"z", 0.01}}}}},
      {"fluid", {{"type", "darcy_compressible"}, {"compressibility", 1e-5}, {"base_pressure", {{"type", "ramp"}, {"rate", 1e7}}}}},
      {"coupling", {{"type", "centroid"}}},
      {"writers", {{{"type", "fluid_profiles"}}, {{"type", "pressure_slice"}, {"material", "glass"}}}}};
  TempDir dir("failure");
  const auto out = run_case(dir, "slice", c);
  const Csv profiles(out / "fluid_profiles.csv"), slice(out / "pressure_slice.csv");
  const auto pt = profiles.column("time_s"), pl = profiles.column("layer"), pp = profiles.column("pressure_Pa");
  const auto st = slice.column("time_s"), sz = slice.column("iz"), sp = slice.column("pressure_Pa"),
             se = slice.column("p_over_E"), sh = slice.column("z_over_H");
  ASSERT_EQ(slice.rows(), 4u * 4u * 10u);  // 4 snapshots of 4 x 10 cells
  double largest = 0;
  for (std::size_t r = 0; r < profiles.rows(); ++r) {
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < slice.rows(); ++k)
      if (st[k] == pt[r] && sz[k] == pl[r]) {
        sum += sp[k], ++n;
        EXPECT_NEAR(se[k], sp[k] / 1e8, 1e-8 * std::abs(sp[k]) / 1e8 + 1e-300);  // 9 digits each
        EXPECT_NEAR(sh[k], (pl[r] + 0.5) / 10, 1e-9);
      }
    ASSERT_EQ(n, 4);
    EXPECT_NEAR(sum / 4, pp[r], 1e-8 * (1 + std::abs(pp[r])));  // both printed to 9 digits
    largest = std::max(largest, std::abs(pp[r]));
  }
  EXPECT_GT(largest, 0.0) << "some pressure to compare";
}

}  // namespace
}  // namespace quicksand::test
