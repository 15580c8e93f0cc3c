// The compressible Darcy solver against closed-form diffusion answers, and the volume and force
// balances of the coupling, each case run through the CLI. A frozen simple-cubic lattice of 1 mm
// spheres fills the fluid domain, one sphere per 1 mm cell (porosity 1 - pi/6 everywhere, so the
// Kozeny-Carman permeability and the diffusivity D = k / (eta phi beta_f) are uniform). A large
// compressibility (1e-5 1/Pa) makes the drainage time H^2/D about 0.9 ms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using std::numbers::pi;

constexpr double d = 1e-3, height = 0.02, width = 0.004;
constexpr double eta = 1e-3, beta = 1e-5;
constexpr double porosity = 1 - pi / 6;

double diffusivity() {
  const double k = d * d * std::pow(porosity, 3) / (180 * std::pow(1 - porosity, 2));  // Kozeny-Carman, C = 180
  return k / (eta * porosity * beta);
}

json layer_case(double duration, const json& fluid, double every) {
  json c = {{"run",
             {{"duration", duration},
              {"dem", {{"time_step", 1e-6}}},
              {"fluid", {{"time_step", 1e-6}, {"adaptive", false}}},
              {"gravity", {0, 0, 0}},
              {"output", {{"progress", "none"}}}}},
            {"domain", {{"lower", {0, 0, 0}}, {"upper", {width, width, height}}, {"periodic", {true, true, false}}}},
            {"materials", {{"glass", {{"density", 2500}, {"youngs_modulus", 1e8}, {"poisson_ratio", 0.23}}}}},
            {"sources", {{{"type", "lattice"}, {"material", "glass"}, {"diameter", d}, {"counts", {4, 4, 20}}, {"frozen", true}}}},
            {"grid", {{"cell_size", d}, {"bottom", {{"z", 0}}}, {"top", {{"z", height}}}}},
            {"fluid", fluid},
            {"coupling", {{"type", "centroid"}}},
            {"writers", {{{"type", "fluid_profiles"}, {"every", every}}}}};
  c["fluid"]["type"] = "darcy_compressible";
  c["fluid"]["compressibility"] = beta;
  return c;
}

// Profiles by sample time: layer -> pressure.
std::map<double, std::vector<double>> read_profiles(const fs::path& out) {
  const Csv csv(out / "fluid_profiles.csv");
  const auto t = csv.column("time_s"), p = csv.column("pressure_Pa"), layer = csv.column("layer");
  std::map<double, std::vector<double>> profiles;
  for (std::size_t r = 0; r < csv.rows(); ++r) {
    auto& v = profiles[t[r]];
    v.resize(static_cast<std::size_t>(layer[r]) + 1);
    v[static_cast<std::size_t>(layer[r])] = p[r];
  }
  return profiles;
}

// Terzaghi (docs/theory.md §6.2): drained at z = 0, impermeable at z = H, uniform u0 at t = 0:
// u/u0 = sum (2/M) sin(M z/H) exp(-M^2 T), M = (2m+1) pi/2, T = D t / H^2.
double terzaghi(double z_over_h, double tv) {
  double u = 0;
  for (int m = 0; m < 200; ++m) {
    const double big_m = (2 * m + 1) * pi / 2;
    u += 2 / big_m * std::sin(big_m * z_over_h) * std::exp(-big_m * big_m * tv);
  }
  return u;
}

double degree_of_consolidation(double tv) {
  double u = 1;
  for (int m = 0; m < 200; ++m) {
    const double big_m = (2 * m + 1) * pi / 2;
    u -= 2 / (big_m * big_m) * std::exp(-big_m * big_m * tv);
  }
  return u;
}

TEST(Terzaghi, TheSeriesOfThisTestReproducesPhysicsMd) {
  // The reference values of docs/theory.md §6.2, to their 5 figures.
  EXPECT_NEAR(degree_of_consolidation(0.05), 0.25231, 1e-5);
  EXPECT_NEAR(degree_of_consolidation(0.20), 0.50409, 1e-5);
  EXPECT_NEAR(degree_of_consolidation(0.50), 0.76395, 1e-5);
  EXPECT_NEAR(terzaghi(0.5, 0.2), 0.55318, 1e-5);
  EXPECT_NEAR(terzaghi(1.0, 0.5), 0.37078, 1e-5);
}

TEST(Terzaghi, IsochronesAndDegreeOfConsolidation) {
  const double u0 = 1000, drainage = height * height / diffusivity();  // ~0.87 ms
  TempDir dir("fluid");
  const auto out = run_case(dir, "terzaghi",
                            layer_case(0.55 * drainage, {{"top", "undrained"}, {"initial_pressure", u0}}, 0.05 * drainage));
  int checked = 0;
  for (const auto& [t, profile] : read_profiles(out)) {
    const double tv = diffusivity() * t / (height * height);
    if (tv < 0.04) continue;  // the first samples: the initial jump at the drained face is not resolved by 20 cells
    double mean = 0, worst = 0;
    for (std::size_t i = 0; i < profile.size(); ++i) {
      const double z = (static_cast<double>(i) + 0.5) / static_cast<double>(profile.size());
      worst = std::max(worst, std::abs(profile[i] / u0 - terzaghi(z, tv)));
      mean += profile[i] / u0 / static_cast<double>(profile.size());
    }
    // 20 cells and steps of 0.00115 H^2/D (backward Euler, first order): the isochrones within
    // 0.6 % of u0 and U within 0.2 % from T = 0.04 on. Measured: worst isochrone error 0.0048 at
    // T = 0.05, 0.0023 at 0.10, 0.0010 from 0.2 on; U 0.0015 low at 0.05, 0.0008 at 0.2-0.5.
    EXPECT_LT(worst, 6e-3) << "T_v = " << tv;
    EXPECT_NEAR(1 - mean, degree_of_consolidation(tv), 2e-3) << "T_v = " << tv;
    ++checked;
  }
  EXPECT_GE(checked, 9);
}

// A base pressure rising at rate r from p = 0, with the top drained (p(H) = 0) or undrained
// (dp/dz(H) = 0), solves p_t = D p_zz, p(0, t) = r t. Derivation: write p = r t s(z) + w with
// s = 1 - z/H (drained) or s = 1 (undrained), so that w vanishes at z = 0, meets the top
// condition, starts at 0 and obeys w_t = D w_zz - r s. Expanding in the eigenfunctions
// sin(L z / H) (L = n pi drained, L = (2m + 1) pi / 2 undrained), in which s has the
// coefficients 2 / L, each mode obeys w_L' = -D (L/H)^2 w_L - 2 r / L, so
// w_L = -(2 r H^2 / (D L^3)) (1 - exp(-D L^2 t / H^2)). For long times the undrained top lags
// the base by r H^2 / (2 D) (the sum of 2 (-1)^m / L^3 is 1/2).
double ramp(double z_over_h, double t, double rate, bool drained) {
  const double tv = diffusivity() * t / (height * height);
  double p = rate * t * (drained ? 1 - z_over_h : 1.0);
  for (int n = 0; n < 400; ++n) {
    const double l = drained ? (n + 1) * pi : (2 * n + 1) * pi / 2;
    p -= 2 * rate * height * height / (diffusivity() * l * l * l) * (1 - std::exp(-l * l * tv)) * std::sin(l * z_over_h);
  }
  return p;
}

void check_ramp(bool drained) {
  const double rate = 1e6, drainage = height * height / diffusivity();
  json fluid = {{"top", drained ? "drained" : "undrained"}, {"base_pressure", {{"type", "ramp"}, {"rate", rate}}}};
  TempDir dir("fluid");
  const auto out = run_case(dir, "ramp", layer_case(2 * drainage, fluid, 0.25 * drainage));
  int checked = 0;
  double last_t = 0, last_top = 0;
  for (const auto& [t, profile] : read_profiles(out)) {
    if (t < 0.1 * drainage) continue;
    for (std::size_t i = 0; i < profile.size(); ++i) {
      const double z = (static_cast<double>(i) + 0.5) / static_cast<double>(profile.size());
      // 1 % of the base pressure, the tolerance (measured: below 0.2 %).
      EXPECT_NEAR(profile[i], ramp(z, t, rate, drained), 0.01 * rate * t) << "t = " << t << " s, layer " << i;
    }
    last_t = t, last_top = profile.back();
    ++checked;
  }
  EXPECT_GE(checked, 7);
  if (!drained) {  // the lag of the top behind the base, against the series and its limit
    const double lag = rate * last_t - last_top, expected = rate * last_t - ramp(1.0 - 0.5 / 20, last_t, rate, false);
    EXPECT_NEAR(lag, expected, 0.01 * expected);
    EXPECT_GT(lag, 0.8 * rate * height * height / (2 * diffusivity()));  // most of the long-time lag r H^2 / 2D
  }
}

// The layer between a fixed bottom plate and a top plate raised at 1 cm/s, water's
// compressibility, an undrained top: the fluid that fills the growing gap comes through the base.
json raised_plate_case(double duration, const std::string& coupling) {
  json c = layer_case(duration, {{"top", "undrained"}}, duration);
  c["domain"]["upper"] = {width, width, 0.024};
  c["sources"][0]["counts"] = {4, 4, 22};
  c["fluid"]["compressibility"] = 4.5e-10;
  c["run"]["fluid"] = {{"time_step", 1e-5}, {"adaptive", false}, {"audit_every", duration / 10}};
  c["plates"] = {{{"name", "bottom"}, {"region", {{"lower", {-1, -1, 0}}, {"upper", {1, 1, 1e-3}}}}},
                 {{"name", "top"}, {"region", {{"lower", {-1, -1, 21e-3}}, {"upper", {1, 1, 22e-3}}}}, {"velocity", {0, 0, 0.01}}}};
  c["grid"] = {{"cell_size", d}, {"bottom", {{"plate", "bottom"}}}, {"top", {{"plate", "top"}}}};
  c["coupling"] = {{"type", coupling}};
  return c;
}

TEST(RaisedPlate, DrawsExactlyItsSweptVolumeThroughTheBase) {
  const double duration = 2e-3, v = 0.01;
  TempDir dir("fluid");
  const auto out = run_case(dir, "raise", raised_plate_case(duration, "centroid"));
  const Csv audit(out / "fluid_audit.csv");
  const double t = audit.column("time_s").back(), drawn = audit.column("base_volume_m3").back();
  // A dh, less what the fluid's compression stores (phi beta V |p| ~ 1e-5 of it) and the solver's
  // 1e-10 residual: 1e-4.
  EXPECT_NEAR(drawn, width * width * v * t, 1e-4 * width * width * v * t);
}

TEST(RaisedPlate, TheFluidForceAuditBalancesAndTheSmoothedDepositIsExact) {
  TempDir dir("fluid");
  const auto out = run_case(dir, "audit", raised_plate_case(1e-3, "smoothed"));
  const Csv audit(out / "fluid_audit.csv");
  const auto force = audit.column("particle_force_z_N"), expected = audit.column("expected_particle_force_z_N");
  const auto plate = audit.column("plate_force_z_N"), base = audit.column("base_force_N");
  const auto deposited = audit.column("deposited_volume_m3"), volume = audit.column("particle_volume_m3");
  ASSERT_GE(audit.rows(), 5u);
  for (std::size_t r = 0; r < audit.rows(); ++r) {
    // Rounding only: sums over 320 particles and 320 cells.
    EXPECT_NEAR(force[r], expected[r], 1e-9 * std::abs(expected[r])) << "row " << r;
    EXPECT_NEAR(force[r] + plate[r], base[r], 1e-9 * std::abs(expected[r])) << "row " << r;
    EXPECT_NEAR(deposited[r], volume[r], 1e-12 * volume[r]) << "row " << r;
    EXPECT_LT(plate[r], 0) << "the raised undrained plate is sucked down";
  }
}

TEST(RaisedPlate, ARestartedFluidRunEndsBitwiseEqual) {
  const double duration = 1e-3;
  json c = raised_plate_case(duration, "smoothed");
  c["run"]["fluid"]["adaptive"] = true;  // the step control's state is in the checkpoint too
  c["run"]["fluid"]["max_time_step"] = 2e-5;
  c["run"]["checkpoint"] = {{"every", duration / 2}, {"at_end", true}};
  TempDir dir("fluid");
  const auto whole = run_case(dir, "whole", c);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(whole / "checkpoints")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 2u);
  dir.write("resume.json", c);
  const auto o = run_shell(cli() + " run resume.json --output resumed --restart " + files.front().string(), dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(read_file(dir.path() / "resumed" / "checkpoints" / files.back().filename()) == read_file(files.back()));
}

TEST(Permeability, FromTheDragLawIsItsSlowFlowLimit) {
  // Gidaspow's dense branch implies Kozeny-Carman with C = 150 (docs/theory.md §5).
  json c = layer_case(1e-5, {{"permeability", "drag_law"}}, 1e-5);
  c["drag"] = {{"type", "gidaspow"}};
  TempDir dir("fluid");
  const auto out = run_case(dir, "k", c);
  const Csv csv(out / "fluid_profiles.csv");
  const double expected = d * d * std::pow(porosity, 3) / (150 * std::pow(1 - porosity, 2));
  for (const double k : csv.column("permeability_m2")) EXPECT_NEAR(k, expected, 1e-8 * expected);  // 9 digits in the CSV
}

// Two-way coupling with moving particles: 10 layers of 4 x 4 free 1 mm glass spheres (a simple
// cubic stack) on a plate, in water, the base pressure ramped at 1 kPa/s under a drained top.
// The particles receive (p_base - 0) A from the fluid (docs/conventions.md), so the plate carries
// W' - p_base A, W' the buoyant weight, and the stack lifts off at p_base = W' / A = 77.05 Pa.
TEST(Fluidization, TheStackLiftsWhenTheBasePressureCarriesItsBuoyantWeight) {
  const double rate = 1000, area = width * width;
  const double buoyant_weight = 160 * pi / 6 * d * d * d * (2500 - 1000) * 9.81;
  json c = layer_case(0.09, {{"base_pressure", {{"type", "ramp"}, {"rate", rate}}}}, 0.0005);
  c["run"]["dem"] = json::object();  // the default step, 0.2 Rayleigh times
  c["run"]["fluid"] = {{"time_step", 1e-4}};
  c["run"]["gravity"] = {0, 0, -9.81};
  c["fluid"].erase("compressibility");  // water
  c["domain"]["upper"] = {width, width, 0.03};
  c["materials"]["glass"]["restitution"] = 0.5;
  c["sources"][0]["counts"] = {4, 4, 11};
  c["sources"][0].erase("frozen");
  c["plates"] = {{{"name", "bottom"}, {"region", {{"lower", {-1, -1, 0}}, {"upper", {1, 1, 1e-3}}}}}};
  c["contact"] = {{"type", "hertz_mindlin"}};
  c["grid"] = {{"cell_size", d}, {"bottom", {{"plate", "bottom"}}}, {"top", {{"z", 0.011}}}};
  c["writers"] = {{{"type", "time_series"}, {"every", 0.0005}}};
  TempDir dir("fluid");
  const auto out = run_case(dir, "lift", c);
  const Csv series(out / "time_series.csv");
  const auto t = series.column("time_s"), force = series.column("bottom_fz_N");
  double lift = 0;
  for (std::size_t r = 0; r < series.rows(); ++r) {
    if (t[r] < 0.03) continue;  // the stack's first elastic oscillations under gravity
    if (lift == 0 && force[r] == 0) lift = t[r];
    // The contacts carry what the fluid does not, within the stack's remaining oscillation
    // (measured up to 0.073 W').
    if (lift == 0) {
      EXPECT_NEAR(-force[r], buoyant_weight - rate * t[r] * area, 0.12 * buoyant_weight) << "t = " << t[r];
    }
  }
  ASSERT_GT(lift, 0) << "the stack never lifted";
  // Measured: off at 76.5 Pa (0.7 % early: the oscillation); 3 % allowed.
  EXPECT_NEAR(rate * lift, buoyant_weight / area, 0.03 * buoyant_weight / area);
  const Csv audit(out / "fluid_audit.csv");
  const auto pf = audit.column("particle_force_z_N"), base = audit.column("base_force_N");
  for (std::size_t r = 0; r < audit.rows(); ++r) EXPECT_NEAR(pf[r], base[r], 1e-9 * buoyant_weight + 1e-9 * std::abs(base[r]));
}

TEST(AdaptiveStep, GrowsFromOneSubstepWithinItsLimit) {
  // No /run/fluid/time_step: the first fluid step is one DEM step (1e-6 s); with a slow ramp
  // the step control grows it, in whole substeps, up to max_time_step and no further.
  json c = layer_case(0.01, {{"base_pressure", {{"type", "ramp"}, {"rate", 100}}}}, 0.01);
  c["run"]["fluid"] = {{"max_time_step", 1e-4}, {"audit_every", 1e-5}};
  TempDir dir("fluid");
  const auto out = run_case(dir, "adaptive", c);
  const auto dt = Csv(out / "fluid_audit.csv").column("fluid_dt_s");
  EXPECT_NEAR(dt.front(), 1e-6, 1e-12);
  EXPECT_NEAR(*std::max_element(dt.begin(), dt.end()), 1e-4, 1e-12);
}

TEST(PorePressureController, DrivesTheBaseInsteadOfTheSolversOwnRamp) {
  // The solver's own base_pressure says 0; controller.pore_pressure ramps it at 1 MPa/s. With one
  // DEM step per fluid step the value a fluid step uses is the controller's at its end exactly.
  json c = layer_case(1e-4, {}, 1e-4);
  c["run"]["fluid"]["audit_every"] = 1e-5;
  c["controllers"] = {{{"type", "pore_pressure"}, {"pressure", {{"type", "ramp"}, {"rate", 1e6}}}}};
  TempDir dir("fluid");
  const auto out = run_case(dir, "controlled", c);
  const Csv audit(out / "fluid_audit.csv");
  const auto t = audit.column("time_s"), p = audit.column("base_pressure_Pa");
  ASSERT_GE(audit.rows(), 9u);
  for (std::size_t r = 0; r < audit.rows(); ++r) EXPECT_NEAR(p[r], 1e6 * t[r], 1e-6 * 1e6 * t[r]) << "t = " << t[r];  // 9 digits
}

TEST(BasalRamp, DrainedTopFollowsTheDiffusionSolution) { check_ramp(true); }
TEST(BasalRamp, UndrainedTopFollowsTheDiffusionSolutionAndLags) { check_ramp(false); }

}  // namespace
}  // namespace quicksand::test
