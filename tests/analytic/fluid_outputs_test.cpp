// The fluid grid as built and the fluid outputs (writer.fluid_monitor, the profiles' Darcy
// velocity, the Darcy solver's logged diffusivity), each case run through the CLI. The bed is
// the frozen simple-cubic lattice of fluid_test.cpp: 1 mm spheres, one per 1 mm cell, porosity
// 1 - pi/6 everywhere, so the Kozeny-Carman permeability is uniform.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using std::numbers::pi;

constexpr double d = 1e-3, height = 0.02, width = 0.004;
constexpr double eta = 1e-3, beta = 1e-7;  // a stiff fluid: the drainage time H^2/c_v is 8.7 us
constexpr double porosity = 1 - pi / 6;
constexpr double p_base = 1000;  // Pa

double permeability() {
  return d * d * std::pow(porosity, 3) / (180 * std::pow(1 - porosity, 2));
}  // C = 180

// The lattice bed between z = 0 and the drained top at H, loaded at the base by a step to
// p_base at t = 0 (Terzaghi's sudden load, here from below).
json seepage_case(double duration, double every) {
  return {{"run",
           {{"duration", duration},
            {"dem", {{"time_step", 1e-6}}},
            {"fluid", {{"time_step", 1e-6}, {"adaptive", false}, {"audit_every", every}}},
            {"gravity", {0, 0, 0}},
            {"output", {{"progress", "none"}}}}},
          {"domain",
           {{"lower", {0, 0, 0}},
            {"upper", {width, width, height}},
            {"periodic", {true, true, false}}}},
          {"materials",
           {{"glass", {{"density", 2500}, {"youngs_modulus", 1e8}, {"poisson_ratio", 0.23}}}}},
          {"sources",
           {{{"type", "lattice"},
             {"material", "glass"},
             {"diameter", d},
             {"counts", {4, 4, 20}},
             {"frozen", true}}}},
          {"grid", {{"cell_size", d}, {"bottom", {{"z", 0}}}, {"top", {{"z", height}}}}},
          {"fluid",
           {{"type", "darcy_compressible"},
            {"compressibility", beta},
            {"viscosity", eta},
            {"base_pressure", {{"type", "step"}, {"before", 0}, {"after", p_base}, {"at", 0}}}}},
          {"coupling", {{"type", "centroid"}}},
          {"writers",
           {{{"type", "fluid_profiles"}, {"every", every}},
            {{"type", "fluid_monitor"},
             {"every", every},
             {"pressure_heights", {0.0002, 0.005, 0.0121, 0.0199}},
             {"flux_heights", {0.01}}}}}};
}

TEST(FluidGrid, CellSizesPerAxisAreRoundedToFitAndRecorded) {
  // Box 4 mm x 4 mm, layer 20 mm; targets [1.5, 2, 1.5] mm: x 4/1.5 = 2.67 -> 3 cells of
  // 1.33333 mm, y 4/2 = 2 cells of exactly 2 mm, z 20/1.5 = 13.3 -> 13 cells of 1.53846 mm.
  json c = seepage_case(1e-6, 1e-6);
  c["grid"]["cell_size"] = {0.0015, 0.002, 0.0015};
  TempDir dir("fluid_outputs");
  const auto out = run_case(dir, "grid", c);
  const json resolved = json::parse(read_file(out / "resolved.json"));
  const json& grid = resolved["provenance"]["derived"]["grid"];
  EXPECT_EQ(grid["cells"], json({3, 2, 13}));
  // Length / count in double precision, written by nlohmann with 17 digits: 1e-15 relative.
  const double expected[3] = {0.004 / 3, 0.002, 0.02 / 13};
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(grid["cell_size_m"][a].get<double>(), expected[a], 1e-15 * expected[a]) << a;
  EXPECT_EQ(grid["requested_cell_size_m"], json({0.0015, 0.002, 0.0015}));
  EXPECT_EQ(grid["rounded"], json({true, false, true}));
  EXPECT_EQ(resolved["grid"]["cell_size"], json({0.0015, 0.002, 0.0015}));  // the case as given
  const std::string log = read_file(out / "run.log");
  EXPECT_NE(log.find("fluid grid: 3 x 2 x 13 cells of 0.00133333 x 0.002 x 0.00153846 m"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("the x edge 0.0015 m does not divide the box's x length (0.004 m): 3 cells of "
                     "0.00133333 m"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("the z edge 0.0015 m does not divide the layer's height (0.02 m): 13 cells of "
                     "0.00153846 m"),
            std::string::npos)
      << log;
  EXPECT_EQ(log.find("the y edge"), std::string::npos) << "2 mm divides 4 mm: no warning\n" << log;
}

TEST(FluidGrid, OneNumberSetsAllThreeAxesWithoutAWarning) {
  TempDir dir("fluid_outputs");
  const auto out = run_case(dir, "cube", seepage_case(1e-6, 1e-6));
  const json grid = json::parse(read_file(out / "resolved.json"))["provenance"]["derived"]["grid"];
  EXPECT_EQ(grid["cells"], json({4, 4, 20}));
  EXPECT_EQ(grid["rounded"], json({false, false, false}));
  EXPECT_EQ(read_file(out / "run.log").find("does not divide"), std::string::npos);
}

// Steady seepage: 100 steps of 0.115 drainage times each leave the slowest mode at ~1e-33 of
// p_base, so the profile is the steady one, p = p_base (1 - z/H). The two-point finite volumes
// reproduce a linear profile exactly (interior distance dz, boundary distance dz/2), so what
// differs is the conjugate-gradient residual (1e-10) and the 10 digits of the CSV: 1e-6 p_base.
class Seepage : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir("fluid_outputs");
    out_ = run_case(*dir_, "seepage", seepage_case(1e-4, 2.5e-5));
  }
  static void TearDownTestSuite() { delete dir_; }
  static inline TempDir* dir_ = nullptr;
  static inline fs::path out_;
};

TEST_F(Seepage, SurfacePressuresAndPressuresAtHeightsAreTheLinearProfile) {
  const Csv m(out_ / "fluid_monitor.csv");
  ASSERT_EQ(m.rows(), 5u);
  EXPECT_EQ(m.column("base_pressure_Pa").front(), p_base)
      << "the step is at p_base at t = 0 itself";
  EXPECT_EQ(m.column("base_pressure_Pa").back(), p_base);
  EXPECT_EQ(m.column("top_pressure_Pa").back(), 0.0) << "drained top";
  const double z[4] = {0.0002, 0.005, 0.0121, 0.0199};
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR(m.column("pressure_" + std::to_string(k) + "_Pa").back(),
                p_base * (1 - z[k] / height), 1e-6 * p_base)
        << "z = " << z[k];
}

TEST_F(Seepage, DarcyVelocityAndFluxesAreDarcysLaw) {
  const double q = permeability() * p_base / (eta * height), area = width * width;  // 0.110 m/s
  const Csv profiles(out_ / "fluid_profiles.csv");
  const auto t = profiles.column("time_s"), vz = profiles.column("darcy_vz_m_s");
  int layers = 0;
  for (std::size_t r = 0; r < profiles.rows(); ++r) {
    if (t[r] < 1e-4 - 1e-12) continue;
    EXPECT_NEAR(vz[r], q, 1e-6 * q) << "row " << r;  // as the pressures: 1e-6 relative
    ++layers;
  }
  EXPECT_EQ(layers, 20);
  const Csv m(out_ / "fluid_monitor.csv");
  const std::pair<const char*, const char*> faces[3] = {
      {"base_flux_m3_s", "base_darcy_velocity_m_s"},
      {"top_flux_m3_s", "top_darcy_velocity_m_s"},
      {"flux_0_m3_s", "darcy_velocity_0_m_s"}};  // z = H/2
  for (const auto& [flux, velocity] : faces) {
    EXPECT_NEAR(m.column(flux).back(), q * area, 1e-6 * q * area) << flux;
    EXPECT_NEAR(m.column(velocity).back(), q, 1e-6 * q) << velocity;
  }
  // The top's outflow is the base inflow the solver reports in the audit (the same steady flux).
  const Csv audit(out_ / "fluid_audit.csv");
  EXPECT_NEAR(m.column("top_flux_m3_s").back(), audit.column("base_inflow_m3_s").back(),
              1e-6 * q * area);
}

TEST_F(Seepage, TheLoggedDiffusivityIsGorens) {
  // c_v = k / (eta phi beta_f) with the lattice's phi and Kozeny-Carman k; logged to 6 digits.
  const std::string log = read_file(out_ / "run.log");
  const std::string key = "c_v = k / (eta phi beta_f) = ";
  const auto at = log.find(key);
  ASSERT_NE(at, std::string::npos) << log;
  const double logged = std::stod(log.substr(at + key.size()));
  const double expected = permeability() / (eta * porosity * beta);  // 46.0 m^2/s
  EXPECT_NEAR(logged, expected, 1e-5 * expected);
  EXPECT_NE(log.find("layer mean porosity 0.476401,"), std::string::npos)
      << log;  // 1 - pi/6 to 6 digits
}

// A step of the base pressure from 0 to p_base at t = 0 under a drained top, the bed at p = 0:
// p_t = c_v p_zz, p(0, t) = p_base, p(H, t) = 0, so with T = c_v t / H^2
// p / p_base = 1 - z/H - sum 2 / (n pi) sin(n pi z/H) exp(-n^2 pi^2 T) (Terzaghi's problem with the
// load at the base; the sine series of 1 - z/H has the coefficients 2 / (n pi)).
double step_load(double z_over_h, double tv) {
  double p = 1 - z_over_h;
  for (int n = 1; n <= 400; ++n)
    p -= 2 / (n * pi) * std::sin(n * pi * z_over_h) * std::exp(-n * n * pi * pi * tv);
  return p;
}

TEST(StepLoad, ABasePressureStepAtTZeroDiffusesAsTheSeries) {
  // beta_f = 1e-5 as in fluid_test.cpp's Terzaghi: H^2/c_v = 0.87 ms, steps of 0.00115 of it.
  const double slow_beta = 1e-5, cv = permeability() / (eta * porosity * slow_beta),
               drainage = height * height / cv;
  json c = seepage_case(0.5 * drainage, 0.05 * drainage);
  c["fluid"]["compressibility"] = slow_beta;
  TempDir dir("fluid_outputs");
  const auto out = run_case(dir, "step", c);
  const Csv profiles(out / "fluid_profiles.csv");
  const auto t = profiles.column("time_s"), layer = profiles.column("layer"),
             p = profiles.column("pressure_Pa");
  int checked = 0;
  double worst = 0;
  for (std::size_t r = 0; r < profiles.rows(); ++r) {
    const double tv = t[r] / drainage;
    if (tv < 0.04)
      continue;  // the jump at the base is not resolved by 20 cells before (as Terzaghi)
    const double z = (layer[r] + 0.5) / 20;
    worst = std::max(worst, std::abs(p[r] / p_base - step_load(z, tv)));
    ++checked;
  }
  // Backward Euler (first order) on 20 cells, as Terzaghi.IsochronesAndDegreeOfConsolidation:
  // 0.6 % of the step from T = 0.04 on. Measured: 0.0048 at T = 0.05, 0.0025 at 0.1, 0.0002 at 0.5.
  EXPECT_LT(worst, 6e-3);
  EXPECT_GE(checked, 9 * 20);
  const Csv m(out / "fluid_monitor.csv");
  EXPECT_EQ(m.column("base_pressure_Pa").front(), p_base);  // the load is there at t = 0 itself
}

// vans_incompressible carries a fluid velocity: its Darcy velocity is eps (u_f - u_s), here
// eps u_f (a frozen bed). Ergun flow through the lattice bed (ErgunBed in vans_test.cpp: Gidaspow
// drag, 1000 Pa over 20 mm, 50 ms, relaxed): in steady incompressible flow through a uniform bed
// the superficial velocity is the same through every face, the solver's own base inflow over A
// (0.0576 m/s). The cell-centred velocities of the collocated projection oscillate odd-even
// about it near the bounds (measured: +-1.1 % in the first and last layers, 1e-4 mid-bed), and
// their mean over the layers is the flux (measured 6e-10): 1.5 % per layer, 1e-6 on the mean.
TEST(VansBed, DarcyVelocityIsEpsTimesTheSlipVelocity) {
  json c = seepage_case(0.05, 0.005);
  c["run"]["dem"]["time_step"] = 1e-4;
  c["run"]["fluid"] = {{"time_step", 1e-4}, {"adaptive", false}, {"audit_every", 0.0025}};
  c["fluid"] = {{"type", "vans_incompressible"},
                {"viscosity", eta},
                {"base_pressure", {{"type", "constant"}, {"value", p_base}}}};
  c["drag"] = {{"type", "gidaspow"}};
  TempDir dir("fluid_outputs");
  const auto out = run_case(dir, "vans", c);
  const Csv audit(out / "fluid_audit.csv");
  const double superficial = audit.column("base_inflow_m3_s").back() / (width * width);
  const Csv profiles(out / "fluid_profiles.csv");
  const auto t = profiles.column("time_s"), vz = profiles.column("darcy_vz_m_s");
  int layers = 0;
  double mean = 0;
  for (std::size_t r = 0; r < profiles.rows(); ++r) {
    if (t[r] < 0.05 - 1e-12) continue;
    EXPECT_NEAR(vz[r], superficial, 0.015 * superficial) << "row " << r;
    mean += vz[r] / 20;
    ++layers;
  }
  EXPECT_EQ(layers, 20);
  EXPECT_NEAR(mean, superficial, 1e-6 * superficial);
  const Csv m(out / "fluid_monitor.csv");
  // The base face is the solver's base inflow (10 digits in both CSVs); the top face is the top
  // cell's (measured 0.7 % high); the face at H/2 the mean of its two cells (measured 1.5e-5).
  EXPECT_NEAR(m.column("base_darcy_velocity_m_s").back(), superficial, 1e-8 * superficial);
  EXPECT_NEAR(m.column("top_darcy_velocity_m_s").back(), superficial, 0.01 * superficial);
  EXPECT_NEAR(m.column("darcy_velocity_0_m_s").back(), superficial, 1e-3 * superficial);
}
}  // namespace
}  // namespace quicksand::test
