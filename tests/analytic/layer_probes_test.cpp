// probe.layer_profiles and probe.rheology through the CLI, on a simple-cubic stack of 1 mm
// glass spheres (4 x 4 x 8, the lowest layer a fixed plate, the highest a top plate pressed
// down and dragged along x at prescribed velocities, no gravity): the bins' solid fractions
// integrate to the stack's pi/6, the fitted volumetric strains integrate to the plate's, the
// compaction's dilatancy is negative, a bin's k_eff is the Kozeny-Carman formula, the rheology numbers are the hand formulas of
// probe.shear's own sigma'_c and thickness, and a restarted run writes the same rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double vz_top = -0.01, vx_top = 0.005;  // m/s: 0.5 % compaction in 3 ms, gamma = 0.25 %

json pressed_stack(double duration, double every) {
  return {{"run", {{"duration", duration}, {"gravity", {0, 0, 0}}, {"output", {{"progress", "none"}}}}},
          {"domain", {{"lower", {0, 0, 0}}, {"upper", {0.004, 0.004, 0.02}}, {"periodic", {true, true, false}}}},
          {"materials", {{"glass", {{"density", 2500}, {"youngs_modulus", 1e8}, {"poisson_ratio", 0.23}, {"restitution", 0.5}}}}},
          {"sources", {{{"type", "lattice"}, {"material", "glass"}, {"diameter", 1e-3}, {"counts", {4, 4, 8}}}}},
          {"plates", {{{"name", "bottom"}, {"region", {{"lower", {-1, -1, -1}}, {"upper", {1, 1, 1e-3}}}}},
                      {{"name", "top"}, {"region", {{"lower", {-1, -1, 7e-3}}, {"upper", {1, 1, 1}}}}, {"velocity", {vx_top, 0, vz_top}}}}},
          {"contact", {{"type", "hertz_mindlin"}}},
          {"probes", {{{"type", "shear"}, {"plate", "top"}, {"bottom", "bottom"}, {"every", every}},
                      {{"type", "layer_profiles"}, {"plate", "top"}, {"bottom", "bottom"}, {"bins", 6}, {"every", every}},
                      {{"type", "rheology"}, {"plate", "top"}, {"bottom", "bottom"}, {"viscosity", 1e-3}, {"every", every}}}}};
}

// The rows of a long-format profile CSV at the sample closest to time t.
std::vector<std::size_t> rows_at(const Csv& csv, double t) {
  const auto time = csv.column("time_s");
  double best = 1e300;
  for (double v : time) best = std::abs(v - t) < std::abs(best - t) ? v : best;
  std::vector<std::size_t> rows;
  for (std::size_t r = 0; r < time.size(); ++r)
    if (time[r] == best) rows.push_back(r);
  return rows;
}

TEST(LayerProbes, APressedStackMeetsTheBulkAndTheHandFormulas) {
  TempDir dir("profiles");
  const auto out = run_case(dir, "stack", pressed_stack(0.003, 2e-5));
  const Csv prof(out / "layer_profiles.csv"), shear(out / "shear.csv"), rheo(out / "rheology.csv");
  const auto phi = prof.column("solid_fraction"), eps = prof.column("volumetric_strain");
  const auto n = prof.column("porosity"), k = prof.column("k_eff_m2"), ratio = prof.column("log10_k_ratio");

  // t = 0: 96 free spheres of 1 mm in 6 mm x 16 mm^2, simple cubic: phi = pi/6 in every bin
  // (each bin holds one layer exactly), so the height mean is pi/6 too (9 printed digits).
  const auto first = rows_at(prof, 0);
  ASSERT_EQ(first.size(), 6u);
  double mean = 0;
  for (auto r : first) {
    mean += phi[r] / 6;
    EXPECT_NEAR(ratio[r], 0.0, 1e-8);  // k_ref is the median of six equal bins
  }
  EXPECT_NEAR(mean, std::numbers::pi / 6, 1e-8);
  EXPECT_NEAR(rheo.column("porosity")[0], 1 - std::numbers::pi / 6, 1e-8);

  // End: the bins' mean eps_v (the integral over height / H) against probe.shear's -dH/H0.
  const auto last = rows_at(prof, 1.0);
  double eps_mean = 0;
  for (auto r : last) eps_mean += eps[r] / 6;
  const double bulk = shear.column("volumetric_strain").back();
  RecordProperty("eps_v_bins_mean", std::to_string(eps_mean));
  RecordProperty("eps_v_bulk", std::to_string(bulk));
  EXPECT_NEAR(bulk, -vz_top * 0.003 / 0.006, 2e-5);  // the plate moved 30 um of 6 mm
  // The fit sees the particles' centres, and the plates' members (which carry the plates'
  // velocity) sit d/2 beyond the inner surfaces: the centres' velocity field spans H + d = 7 mm
  // while the bulk strain is over H = 6 mm, so the bins' strains integrate to H/(H + d) = 6/7 of
  // it for an affine field (d/(H + d) = 2.6 % short for the paper's 38 d). 1 %: the compression
  // front makes the profile less than affine early on. Measured: 0.004307 against
  // 6/7 x 0.005004 = 0.004289 (0.4 %).
  EXPECT_NEAR(eps_mean, bulk * 6.0 / 7.0, 0.01 * bulk * 6.0 / 7.0);

  // D = -eps_v / gamma with gamma = probe.shear's plate strain: the stack compacts, so D < 0
  // (compaction) in every bin. 1e-6: the two files' 10 printed digits.
  const double gamma = shear.column("shear_strain").back();
  const auto dil = prof.column("dilatancy");
  for (auto r : last) {
    EXPECT_GT(eps[r], 0) << r;
    EXPECT_NEAR(dil[r], -eps[r] / gamma, 1e-6 * std::abs(dil[r])) << r;
  }

  // Every bin of every sample: k_eff = d^2 n^3 / (180 (1 - n)^2) with d = 1 mm.
  for (std::size_t r = 0; r < prof.rows(); ++r)
    EXPECT_NEAR(k[r], 1e-6 * std::pow(n[r], 3) / (180 * std::pow(1 - n[r], 2)), 1e-8 * k[r]) << r;

  // Rheology against hand computation from probe.shear's row of the same time: P' = sigma'_c,
  // gamma_dot = V / H with V = 5 mm/s, I_v = 1e-3 gamma_dot / P', I = gamma_dot d sqrt(2500/P').
  ASSERT_EQ(rheo.rows(), shear.rows());
  const auto pp = rheo.column("P_prime_Pa"), rate = rheo.column("shear_rate_1_s"), iv = rheo.column("viscous_number");
  const auto inertial = rheo.column("inertial_number"), sc = shear.column("sigma_c_Pa"), h = shear.column("thickness_m");
  std::size_t checked = 0;
  for (std::size_t r = 0; r < rheo.rows(); ++r) {
    EXPECT_EQ(pp[r], sc[r]) << r;  // the same kernel, the same printing
    EXPECT_NEAR(rate[r], vx_top / h[r], 1e-8 * rate[r]) << r;
    if (!(sc[r] > 0)) continue;
    EXPECT_NEAR(iv[r], 1e-3 * rate[r] / sc[r], 1e-8 * iv[r]) << r;
    EXPECT_NEAR(inertial[r], rate[r] * 1e-3 * std::sqrt(2500 / sc[r]), 1e-8 * inertial[r]) << r;
    ++checked;
  }
  EXPECT_GT(checked, rheo.rows() / 2);
}

TEST(LayerProbes, ARestartedRunWritesTheSameRows) {
  // The probes' running state (first porosities, k_ref, strain integrals) is in the checkpoint:
  // the resumed run's files equal the uninterrupted run's, byte for byte.
  const double duration = 0.002;
  json c = pressed_stack(duration, 1e-4);
  c["run"]["checkpoint"] = {{"every", duration / 2}, {"at_end", false}};
  TempDir dir("profiles");
  const auto whole = run_case(dir, "whole", c);
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(whole / "checkpoints")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty());
  dir.write("resume.json", c);
  const auto o = run_shell(cli() + " run resume.json --output resumed --restart " + files[0].string(), dir.path());
  ASSERT_EQ(o.exit_code, 0) << o.err;
  for (const char* name : {"layer_profiles.csv", "rheology.csv"})
    EXPECT_TRUE(read_file(whole / name) == read_file(dir.path() / "resumed" / name)) << name;
}

// docs/examples/fluidized_stack.json for 5 ms: 10 layers of 8 x 8 spheres on a plate in water
// under a drained top, the base pressure ramped at 1 kPa/s, 5 grid layers of 2 mm.
json fluid_stack() {
  return {{"run", {{"duration", 0.005}, {"fluid", {{"time_step", 1e-4}}}, {"output", {{"progress", "none"}}}}},
          {"domain", {{"lower", {0, 0, 0}}, {"upper", {0.008, 0.008, 0.03}}, {"periodic", {true, true, false}}}},
          {"materials", {{"glass", {{"density", 2500}, {"youngs_modulus", 1e8}, {"poisson_ratio", 0.23}, {"friction", 0.5}, {"restitution", 0.5}}}}},
          {"sources", {{{"type", "lattice"}, {"material", "glass"}, {"diameter", 1e-3}, {"counts", {8, 8, 11}}}}},
          {"plates", {{{"name", "bottom"}, {"region", {{"lower", {-1, -1, 0}}, {"upper", {1, 1, 0.001}}}}}}},
          {"contact", {{"type", "hertz_mindlin"}}},
          {"grid", {{"cell_size", 0.002}, {"bottom", {{"plate", "bottom"}}}, {"top", {{"z", 0.011}}}}},
          {"fluid", {{"type", "darcy_compressible"}, {"top", "drained"}, {"base_pressure", {{"type", "ramp"}, {"rate", 1000}}}}},
          {"coupling", {{"type", "smoothed"}}},
          {"writers", {{{"type", "fluid_profiles"}, {"every", 1e-3}}}},
          {"probes", {{{"type", "layer_profiles"}, {"material", "glass"}, {"every", 1e-3}}}}};
}

TEST(LayerProbes, WithAFluidTheBinsAreTheGridsLayers) {
  TempDir dir("profiles");
  const auto out = run_case(dir, "fluid", fluid_stack());
  const Csv prof(out / "layer_profiles.csv"), grid(out / "fluid_profiles.csv");
  const auto t1 = prof.column("time_s"), t2 = grid.column("time_s"), z1 = prof.column("z_m"), z2 = grid.column("z_m");
  const auto p1 = prof.column("pressure_Pa"), p2 = grid.column("pressure_Pa"), pe = prof.column("p_over_E");
  const auto n1 = prof.column("porosity"), n2 = grid.column("porosity");
  const auto k1 = prof.column("k_eff_m2"), k2 = grid.column("permeability_m2");
  std::size_t matched = 0;
  double worst_n = 0, worst_k = 0;
  for (std::size_t a = 0; a < prof.rows(); ++a)
    for (std::size_t b = 0; b < grid.rows(); ++b) {
      if (std::abs(t1[a] - t2[b]) > 1e-9 || std::abs(z1[a] - z2[b]) > 1e-9) continue;
      ++matched;
      // The same layer means (pressure_at_height at a layer's centre), both printed to 9 digits.
      EXPECT_NEAR(p1[a], p2[b], 1e-8 * std::abs(p2[b]) + 1e-9) << a;
      EXPECT_NEAR(pe[a], p1[a] / 1e8, 1e-8 * std::abs(pe[a]) + 1e-18) << a;
      worst_n = std::max(worst_n, std::abs(n1[a] - n2[b]));
      worst_k = std::max(worst_k, std::abs(k1[a] / k2[b] - 1));
    }
  EXPECT_EQ(matched, 5u * 6u);  // 5 layers at t = 0, 1, ..., 5 ms
  // The probe's exact slab volumes against the smoothed coupling's deposit (a hat kernel,
  // reflected at the bounds): not the same weighting, so they differ where spheres straddle the
  // layer faces as the stack compresses and rises. Measured: 3.8e-4 in porosity, and so 3.8e-3
  // in the solver's own Kozeny-Carman (C_K = 180) permeability (dk/k = (3/n + 2/(1-n)) dn);
  // bounds 2.5 times that.
  RecordProperty("largest_porosity_difference", std::to_string(worst_n));
  RecordProperty("largest_permeability_ratio_error", std::to_string(worst_k));
  EXPECT_LT(worst_n, 1e-3);
  EXPECT_LT(worst_k, 1e-2);
}

}  // namespace
}  // namespace quicksand::test
