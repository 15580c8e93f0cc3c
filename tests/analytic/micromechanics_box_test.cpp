// probe.fabric and probe.stress on a random packing in a fully periodic box, through the CLI:
// spheres placed at random without overlap (periodic images included) at a solid fraction of
// 0.30, then the whole box compressed affinely by 7 % (to 0.37), so that near neighbours overlap in
// statistically isotropic directions and many contacts cross the periodic faces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include "analytic_cases.hpp"

namespace quicksand::test {
namespace {

using nlohmann::json;
constexpr double pi = std::numbers::pi;

struct Packing {
  json particles = json::array();
  std::vector<double> radius;                   // by tag (the insertion order)
  std::vector<std::array<double, 3>> velocity;  // m/s, by tag
  double side = 0;                              // m, the periodic cube's edge
};

double uniform(std::mt19937_64& g) { return static_cast<double>(g() >> 11) * 0x1.0p-53; }

Packing compressed_packing(std::size_t n, double scale, bool moving) {
  std::mt19937_64 gen(17);
  std::vector<double> d(n);
  double volume = 0;
  for (auto& v : d) v = 0.9e-3 + 0.2e-3 * uniform(gen), volume += pi * v * v * v / 6;
  const double side = std::cbrt(volume / 0.30);
  // Cells at least the largest diameter wide: a candidate is checked against 27 cells only.
  const int cells = static_cast<int>(side / 1.1e-3);
  const double width = side / cells;
  std::vector<std::vector<std::size_t>> members(static_cast<std::size_t>(cells * cells * cells));
  auto cell_of = [&](double v) { return std::min(cells - 1, static_cast<int>(v / width)); };
  std::vector<std::array<double, 3>> x;
  while (x.size() < n) {  // random sequential addition, periodic minimum image
    const std::array<double, 3> c = {side * uniform(gen), side * uniform(gen), side * uniform(gen)};
    const int ci = cell_of(c[0]), cj = cell_of(c[1]), ck = cell_of(c[2]);
    bool free = true;
    for (int a = -1; a <= 1 && free; ++a)
      for (int b = -1; b <= 1 && free; ++b)
        for (int e = -1; e <= 1 && free; ++e) {
          const int m = ((ci + a + cells) % cells) * cells * cells +
                        ((cj + b + cells) % cells) * cells + (ck + e + cells) % cells;
          for (const std::size_t k : members[static_cast<std::size_t>(m)]) {
            double r2 = 0;
            for (int q = 0; q < 3; ++q) {
              double dq = c[q] - x[k][q];
              dq -= side * std::round(dq / side);
              r2 += dq * dq;
            }
            const double reach = 0.5 * (d[x.size()] + d[k]);
            if (r2 < reach * reach) free = false;
          }
        }
    if (!free) continue;
    members[static_cast<std::size_t>(ci * cells * cells + cj * cells + ck)].push_back(x.size());
    x.push_back(c);
  }
  Packing p;
  p.side = scale * side;
  for (std::size_t k = 0; k < n; ++k) {
    const double v = moving ? 0.02 : 0.0;
    p.velocity.push_back(
        {v * (2 * uniform(gen) - 1), v * (2 * uniform(gen) - 1), v * (2 * uniform(gen) - 1)});
    p.particles.push_back({{"position", {scale * x[k][0], scale * x[k][1], scale * x[k][2]}},
                           {"diameter", d[k]},
                           {"material", "glass"},
                           {"velocity", p.velocity.back()}});
    p.radius.push_back(0.5 * d[k]);
  }
  return p;
}

json box_case(const Packing& p, double duration, const json& probes, const json& writers) {
  return {
      {"run", {{"duration", duration}, {"gravity", {0, 0, 0}}, {"output", {{"progress", "none"}}}}},
      {"domain",
       {{"lower", {0, 0, 0}},
        {"upper", {p.side, p.side, p.side}},
        {"periodic", {true, true, true}}}},
      {"materials",
       {{"glass",
         {{"density", 2500},
          {"youngs_modulus", 1e8},
          {"poisson_ratio", 0.23},
          {"restitution", 0.5}}}}},
      {"sources", {{{"type", "list"}, {"particles", p.particles}}}},
      {"contact", {{"type", "hertz_mindlin"}}},
      {"probes", probes},
      {"writers", writers}};
}

TEST(FabricProbe, IsotropicRandomPackingStaysBelowItsSamplingBound) {
  // Isotropic contact directions: the projected a_c has RMS 2/sqrt(N_c) and stays below
  // 2 sqrt(ln(1e6)/N_c) = 7.43/sqrt(N_c) with probability 1 - 1e-6; the 3-D a_c has RMS
  // 7.5/sqrt(N_c), bound 22.5/sqrt(N_c) (3 RMS; fabric_kernel_test.cpp derives both). The contact
  // set is probe.coordination's (counts equal); it must be large enough for the bound to mean
  // something (> 500; measured: 914 contacts, a_c = 0.060 against 0.246, a_F = 0.023, a_c_3d =
  // 0.199 against 0.744).
  const Packing p = compressed_packing(1500, 0.93, false);
  const json probes = {{{"type", "fabric"}, {"every", 1.0}, {"histogram_bins", 0}},
                       {{"type", "coordination"}, {"every", 1.0}}};
  TempDir dir("fabric");
  const auto out = run_case(dir, "box", box_case(p, 1e-6, probes, json::array()));
  const Csv f(out / "fabric.csv");
  const double contacts = f.column("contacts").front();
  EXPECT_EQ(contacts, Csv(out / "coordination.csv").column("contacts").front());
  EXPECT_GT(contacts, 500);
  const double root = std::sqrt(contacts);
  EXPECT_LT(f.column("a_c").front(), 7.43 / root);
  EXPECT_LT(f.column("a_F").front(), 7.43 / root);
  EXPECT_LT(std::abs(f.column("a_c_3d").front()), 22.5 / root);
  EXPECT_NEAR(f.column("phi_xx").front() + f.column("phi_yy").front() + f.column("phi_zz").front(),
              1.0, 3e-6);
}

TEST(StressProbe, PeriodicBoxInMotionEqualsTheContactVirial) {
  // The compressed box with random velocities (+-0.02 m/s) for 40 us (about 16 steps), so that
  // tangential forces build up: the probe's sigma over the whole box equals sum_c f l / V summed
  // here from the contacts writer's rows, f = F_n n - F_t (the writer's F_t acts on i),
  // l = (r_i + r_j - overlap) n, with no periodic image of our own. The probe writes 10
  // significant digits: tolerance 1e-7 of p. Measured: p = 36.9 kPa at t = 0 (914 contacts), 2.08
  // kPa at 41 us (297 contacts: the overlaps relax into motion).
  const Packing p = compressed_packing(1500, 0.93, true);
  const json probes = {
      {{"type", "stress"}, {"every", 2e-5}},
      {{"type", "stress"}, {"every", 2e-5}, {"kinetic", true}, {"file", "kinetic.csv"}}};
  const json writers = {{{"type", "contacts"}, {"every", 2e-5}}};
  TempDir dir("stress");
  const auto out = run_case(dir, "box", box_case(p, 4e-5, probes, writers));
  const Csv stress(out / "stress.csv"), rows(out / "contacts.csv");
  const double t = stress.column("time_s").back(), volume = p.side * p.side * p.side;
  ASSERT_GT(t, 3e-5);
  const auto time = rows.column("time_s"), ti = rows.column("tag_i"), tj = rows.column("tag_j");
  const auto overlap = rows.column("overlap_m"), fn = rows.column("normal_force_N");
  const std::array<std::vector<double>, 3> n = {rows.column("normal_x"), rows.column("normal_y"),
                                                rows.column("normal_z")};
  const std::array<std::vector<double>, 3> ft = {rows.column("ft_x_N"), rows.column("ft_y_N"),
                                                 rows.column("ft_z_N")};
  double sigma[3][3] = {};
  std::size_t contacts = 0, with_tangential = 0;
  for (std::size_t r = 0; r < time.size(); ++r) {
    if (std::abs(time[r] - t) > 1e-12) continue;
    const double arm = p.radius[static_cast<std::size_t>(ti[r])] +
                       p.radius[static_cast<std::size_t>(tj[r])] - overlap[r];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        sigma[a][b] += (fn[r] * n[a][r] - ft[a][r]) * arm * n[b][r] / volume;
    ++contacts;
    with_tangential += std::abs(ft[0][r]) + std::abs(ft[1][r]) + std::abs(ft[2][r]) > 0;
  }
  EXPECT_EQ(stress.column("contacts").back(), static_cast<double>(contacts));
  EXPECT_GT(with_tangential, contacts / 2);  // the tangential part is exercised
  const double mean = (sigma[0][0] + sigma[1][1] + sigma[2][2]) / 3;
  EXPECT_GT(mean, 0.0);  // compressed: positive, compression positive
  EXPECT_NEAR(stress.column("p_Pa").back(), mean, 1e-7 * mean);
  const char* names[3][3] = {{"sigma_xx_Pa", "sigma_xy_Pa", "sigma_xz_Pa"},
                             {"sigma_yx_Pa", "sigma_yy_Pa", "sigma_yz_Pa"},
                             {"sigma_zx_Pa", "sigma_zy_Pa", "sigma_zz_Pa"}};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      EXPECT_NEAR(stress.column(names[a][b]).back(), sigma[a][b], 1e-7 * mean) << names[a][b];
  // The kinetic part at t = 0, from the velocities given: (1/3V) sum m |v - <v>|^2 (mass-weighted
  // mean), to the CSV's 10 digits.
  double mass = 0, momentum[3] = {}, sum = 0;
  for (std::size_t k = 0; k < p.radius.size(); ++k) {
    const double m = 2500 * 4 * pi / 3 * std::pow(p.radius[k], 3);
    mass += m;
    for (int q = 0; q < 3; ++q) momentum[q] += m * p.velocity[k][q];
  }
  for (std::size_t k = 0; k < p.radius.size(); ++k)
    for (int q = 0; q < 3; ++q)
      sum += 2500 * 4 * pi / 3 * std::pow(p.radius[k], 3) *
             std::pow(p.velocity[k][q] - momentum[q] / mass, 2);
  const Csv kinetic(out / "kinetic.csv");
  EXPECT_NEAR(kinetic.column("p_kinetic_Pa").front(), sum / (3 * volume),
              1e-8 * sum / (3 * volume));
  EXPECT_NEAR(kinetic.column("p_Pa").front(), stress.column("p_Pa").front() + sum / (3 * volume),
              1e-7 * stress.column("p_Pa").front());
  EXPECT_EQ(stress.column("p_kinetic_Pa").front(), 0.0);  // off by default
}

}  // namespace
}  // namespace quicksand::test
