#include "analytic_cases.hpp"

#include <cmath>
#include <numbers>

namespace quicksand::test {

using nlohmann::json;

double Glass::mass() { return density * std::numbers::pi * diameter * diameter * diameter / 6; }
double Glass::e_star() { return youngs / (2 * (1 - poisson * poisson)); }

json contact_case(const json& particles, double restitution, double friction, const json& contact,
                  double duration) {
  return {
      {"run",
       {{"duration", duration},
        {"dem", {{"rayleigh_fraction", 0.02}}},
        {"gravity", {0, 0, 0}},
        {"output", {{"every", 1e-12}, {"progress", "none"}}}}},
      {"materials",
       {{"glass",
         {{"density", Glass::density}, {"youngs_modulus", Glass::youngs}, {"poisson_ratio", Glass::poisson},
          {"friction", friction}, {"restitution", restitution}}}}},
      {"sources", {{{"type", "list"}, {"particles", particles}}}},
      {"contact", contact},
      {"probes", {{{"type", "particle_trace"}}}},
  };
}

json layered_spheres() {
  const double d = Glass::diameter, a = 0.9999 * d;
  json particles = json::array();
  for (int k = 0; k < 6; ++k)
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j)
        particles.push_back({{"position", {a * (i + 0.5) + 0.05 * d * (k % 2), a * (j + 0.5), d * (0.5 + k)}},
                             {"diameter", d},
                             {"material", "glass"}});
  return particles;
}

json sheared_layers(double duration, double top_speed) {
  const double d = Glass::diameter, a = 0.9999 * d;
  json c = contact_case(layered_spheres(), 0.5, 0.5, {{"type", "hertz_mindlin"}}, duration);
  c.erase("probes");
  c["domain"] = {{"lower", {0, 0, 0}}, {"upper", {10 * a, 10 * a, 10 * d}}, {"periodic", {true, true, false}}};
  c["run"]["gravity"] = {0, 0, -9.81};
  c["run"]["dem"] = {{"rayleigh_fraction", 0.2}, {"skin_fraction", 0.004}, {"reorder_every", 2}};
  c["run"]["fluid"] = {{"time_step", 2e-5}, {"adaptive", false}};
  c["plates"] = {{{"name", "bottom"}, {"region", {{"lower", {-1, -1, 0}}, {"upper", {1, 1, 0.6 * d}}}}},
                 {{"name", "top"},
                  {"region", {{"lower", {-1, -1, 5.3 * d}}, {"upper", {1, 1, 1}}}},
                  {"free_axes", {false, false, true}},
                  {"velocity", {top_speed, 0, 0}}}};
  return c;
}

json floor_wall() {
  return json::array({{{"point", {0, 0, 0}}, {"normal", {0, 0, 1}}, {"material", "glass"}}});
}

Trace read_trace(const std::filesystem::path& file, int tag) {
  const Csv csv(file);
  const auto tags = csv.column("tag");
  const auto t = csv.column("time_s"), x = csv.column("x_m"), z = csv.column("z_m"), vx = csv.column("vx_m_s"),
             vz = csv.column("vz_m_s"), wy = csv.column("wy_rad_s"), fx = csv.column("fx_N"),
             fz = csv.column("fz_N");
  Trace out;
  for (std::size_t k = 0; k < tags.size(); ++k) {
    if (static_cast<int>(tags[k]) != tag) continue;
    out.t.push_back(t[k]);
    out.x.push_back(x[k]);
    out.z.push_back(z[k]);
    out.vx.push_back(vx[k]);
    out.vz.push_back(vz[k]);
    out.wy.push_back(wy[k]);
    out.fx.push_back(fx[k]);
    out.fz.push_back(fz[k]);
  }
  return out;
}

double dem_time_step(const std::filesystem::path& output) {
  const auto resolved = json::parse(read_file(output / "resolved.json"));
  return resolved["provenance"]["derived"]["dem_time_step_s"].get<double>();
}

json stack_case(double duration, const json& controllers) {
  return {{"run", {{"duration", duration}, {"gravity", {0, 0, 0}}, {"output", {{"progress", "none"}}}}},
          {"domain", {{"lower", {0, 0, 0}}, {"upper", {0.004, 0.004, 0.02}}, {"periodic", {true, true, false}}}},
          {"materials", {{"glass", {{"density", 2500}, {"youngs_modulus", 1e8}, {"poisson_ratio", 0.23}, {"restitution", 0.5}}}}},
          {"sources", {{{"type", "lattice"}, {"material", "glass"}, {"diameter", 1e-3}, {"counts", {4, 4, 8}}}}},
          {"plates", {{{"name", "bottom"}, {"region", {{"lower", {-1, -1, -1}}, {"upper", {1, 1, 1e-3}}}}},
                      {{"name", "top"}, {"region", {{"lower", {-1, -1, 7e-3}}, {"upper", {1, 1, 1}}}}}}},
          {"contact", {{"type", "hertz_mindlin"}}},
          {"controllers", controllers},
          {"probes", {{{"type", "shear"}, {"plate", "top"}, {"bottom", "bottom"}, {"every", 1e-4}}}}};
}

json servo(const json& stress) {
  return {{"type", "servo_normal_stress"}, {"plate", "top"}, {"stress", stress}};
}

}  // namespace quicksand::test
