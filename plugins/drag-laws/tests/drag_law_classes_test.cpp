// The registered classes: built from their schemas' defaults, reading every key they declare,
// adapting the kernels, finite and non-negative everywhere, with a Stokes-like limit at zero slip.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "beetstra.hpp"
#include "di_felice.hpp"
#include "drag_test_support.hpp"
#include "gidaspow.hpp"
#include "koch_hill.hpp"
#include "quicksand/config/schema_check.hpp"
#include "quicksand/parameters.hpp"
#include "schiller_naumann.hpp"
#include "syamlal_obrien.hpp"
#include "wen_yu.hpp"

namespace quicksand::drag {
namespace {

using namespace quicksand::drag::fixture;
using nlohmann::json;

json schema_of(const std::string& name) {
  std::ifstream file(std::string(QUICKSAND_SOURCE_DIR) + "/schemas/drag/" + name + ".schema.json");
  return json::parse(file);
}

// The law `Law` built as the framework builds it: from `given` with the schema's defaults filled
// in.
template <class Law>
std::unique_ptr<Law> make_law(const std::string& name, json given = json::object()) {
  fill_defaults(schema_of(name), given);
  Parameters params(given);
  auto law = std::make_unique<Law>(params);
  EXPECT_TRUE(params.unread().empty()) << name << " never reads " << params.unread().front();
  return law;
}

struct NamedLaw {
  std::string name;
  std::unique_ptr<DragLaw> law;
};

std::vector<NamedLaw> all_laws() {
  std::vector<NamedLaw> laws;
  laws.push_back({"syamlal_obrien", make_law<SyamlalOBrien>("syamlal_obrien")});
  laws.push_back({"di_felice", make_law<DiFelice>("di_felice")});
  laws.push_back({"wen_yu", make_law<WenYu>("wen_yu")});
  laws.push_back({"gidaspow", make_law<Gidaspow>("gidaspow")});
  laws.push_back({"gidaspow blend", make_law<Gidaspow>("gidaspow", {{"blend", true}})});
  laws.push_back({"beetstra", make_law<Beetstra>("beetstra")});
  laws.push_back({"koch_hill", make_law<KochHill>("koch_hill")});
  laws.push_back({"schiller_naumann", make_law<SchillerNaumann>("schiller_naumann")});
  return laws;
}

TEST(DragLawSchemas, NameTheirTypeAndPluginAndHoldTheMfixDefaults) {
  for (const auto& name : {"syamlal_obrien", "di_felice", "wen_yu", "gidaspow", "beetstra",
                           "koch_hill", "schiller_naumann"}) {
    const json schema = schema_of(name);
    EXPECT_EQ(schema.at("title"), name);
    EXPECT_EQ(schema.at("x-plugin"), "drag_laws") << name;
    EXPECT_EQ(schema.at("additionalProperties"), false) << name;
  }
  json so = json::object();
  fill_defaults(schema_of("syamlal_obrien"), so);
  EXPECT_EQ(so, (json{{"c1", 0.8}, {"d1", 2.65}}));  // MFIX's DRAG_C1, DRAG_D1
  json gidaspow = json::object();
  fill_defaults(schema_of("gidaspow"), gidaspow);
  EXPECT_EQ(gidaspow, (json{{"blend", false}}));
}

// f = (beta/eps_s) V_p of the kernel, exactly, at states on both sides of every branch point.
TEST(DragLawClasses, AdaptTheirKernels) {
  const auto laws = all_laws();
  const SyamlalOBrienConstants mfix{};
  for (double eps : {0.4, 0.8, 0.85, 0.9, 1.0}) {
    for (double speed : {0.0, 1e-3, 1.0}) {
      const DragInput in = water(eps, speed);
      const double volume = sphere_volume(diameter);
      SCOPED_TRACE(::testing::Message() << "eps " << eps << ", |u| " << speed);
      EXPECT_DOUBLE_EQ(laws[0].law->coefficient(in),
                       syamlal_obrien_beta_over_eps_s(in, mfix) * volume);
      EXPECT_DOUBLE_EQ(laws[1].law->coefficient(in), di_felice_coefficient(in));
      EXPECT_DOUBLE_EQ(laws[2].law->coefficient(in), wen_yu_beta_over_eps_s(in) * volume);
      EXPECT_DOUBLE_EQ(laws[3].law->coefficient(in), gidaspow_beta_over_eps_s(in) * volume);
      EXPECT_DOUBLE_EQ(laws[4].law->coefficient(in), gidaspow_blend_beta_over_eps_s(in) * volume);
      EXPECT_DOUBLE_EQ(laws[5].law->coefficient(in), beetstra_beta_over_eps_s(in) * volume);
      EXPECT_DOUBLE_EQ(laws[6].law->coefficient(in), koch_hill_beta_over_eps_s(in) * volume);
      EXPECT_DOUBLE_EQ(laws[7].law->coefficient(in), schiller_naumann_coefficient(in));
    }
  }
}

// Every law over dense to dilute beds (through Koch-Hill's branch points phi = 0.01, 0.0953, 0.1,
// 0.4 and Gidaspow's 0.8) and slip speeds from 0 to Re = 1e5.
TEST(DragLawClasses, FiniteAndNonNegativeEverywhere) {
  for (const auto& [name, law] : all_laws())
    for (double eps :
         {0.2, 0.36, 0.4, 0.6, 0.61, 0.8, 0.81, 0.85, 0.9, 0.9047, 0.95, 0.99, 0.995, 1.0})
      for (double speed : {0.0, 1e-14, 1e-9, 1e-6, 1e-3, 0.1, 1.0, 10.0, 100.0}) {
        const double f = law->coefficient(water(eps, speed));
        EXPECT_TRUE(std::isfinite(f) && f >= 0.0)
            << name << " at eps " << eps << ", |u| " << speed << ": " << f;
      }
}

// The closed-form limits at zero slip (f in kg/s), at eps 0.4 and 1, to rounding (1e-12).
TEST(DragLawClasses, StokesLikeLimitAtZeroSlip) {
  const double mu = water_viscosity;
  const double d = diameter;
  const double volume = sphere_volume(d);
  const double stokes = 3.0 * std::numbers::pi * mu * d;
  const double e = 0.4;
  const double phi = 1.0 - e;
  const double ergun = 150.0 * phi * mu / (e * d * d) * volume;
  const double wen_yu = stokes * std::pow(e, -2.65);
  const double blend_weight = gidaspow_blend_weight(e);
  const std::vector<double> at_dense = {
      17.28 * mu * e / (std::pow(e, 4.14) * d * d) * volume,  // A = eps^4.14
      2.88 * std::numbers::pi * mu * d * std::pow(e, -2.7),   // chi = 3.7
      wen_yu,
      ergun,
      (1.0 - blend_weight) * ergun + blend_weight * wen_yu,
      18.0 * mu * e * (10.0 * phi / (e * e) + e * e * (1.0 + 1.5 * std::sqrt(phi))) / (d * d) *
          volume,
      93.75 * 18.0 * mu * e * e / (d * d) * volume,  // F0 = 10 phi/eps^3
      stokes};
  // At eps = 1 the laws built on Dalla Valle give 23.04/24 of Stokes; the blend keeps 0.6 % Ergun
  // weight.
  const std::vector<double> at_one = {
      0.96 * stokes, 0.96 * stokes, stokes, stokes, gidaspow_blend_weight(1.0) * stokes,
      stokes,        stokes,        stokes};
  const auto laws = all_laws();
  for (std::size_t k = 0; k < laws.size(); ++k) {
    EXPECT_NEAR(laws[k].law->coefficient(water(e, 0.0)), at_dense[k], 1e-12 * at_dense[k])
        << laws[k].name;
    EXPECT_NEAR(laws[k].law->coefficient(water(1.0, 0.0)), at_one[k], 1e-12 * at_one[k])
        << laws[k].name;
  }
}

// Zero slip is the end of a continuous limit, not a special case: at |u| = 1e-14 m/s (Re = 1e-11)
// every law is within 1e-5 of its zero-slip value. The slowest term to vanish is Dalla Valle's
// sqrt(Re): 2 (0.63/4.8) sqrt(Re/A) = 5.5e-6 for Syamlal-O'Brien at eps 0.4.
TEST(DragLawClasses, ContinuousAtZeroSlip) {
  for (const auto& [name, law] : all_laws())
    for (double eps : {0.4, 0.7, 0.9, 1.0}) {
      const double at_zero = law->coefficient(water(eps, 0.0));
      EXPECT_NEAR(law->coefficient(water(eps, 1e-14)) / at_zero, 1.0, 1e-5)
          << name << " at eps " << eps;
    }
}

// docs/theory.md §4.3 and §5 through the DragLaw interface, at eps 0.40: Syamlal-O'Brien's closed
// form 8.69e-10 m^2 (3 figures); the interface's default, evaluated at Re = 1e-8, sits
// 2 (0.63/4.8) sqrt(1e-8/A) = 1.75e-4 below it (within 2e-4); Gidaspow's default is Kozeny-Carman
// with C = 150, 1.185e-9 m^2 (4 figures).
TEST(DragLawClasses, SlowFlowPermeability) {
  const auto so = make_law<SyamlalOBrien>("syamlal_obrien");
  const double k_so = so->slow_flow_permeability(0.4, diameter, water_density, water_viscosity);
  EXPECT_NEAR(k_so, 8.69e-10, printed_tolerance(3) * 8.69e-10);
  EXPECT_DOUBLE_EQ(k_so, syamlal_obrien_slow_flow_permeability(0.4, diameter));
  const double k_default =
      so->DragLaw::slow_flow_permeability(0.4, diameter, water_density, water_viscosity);
  EXPECT_NEAR(k_default / k_so, 1.0 - 1.75e-4, 2e-5);
  const auto gidaspow = make_law<Gidaspow>("gidaspow");
  const double k_gidaspow =
      gidaspow->slow_flow_permeability(0.4, diameter, water_density, water_viscosity);
  EXPECT_NEAR(k_gidaspow, 1.185e-9, printed_tolerance(4) * 1.185e-9);
  EXPECT_TRUE(
      std::isinf(so->slow_flow_permeability(1.0, diameter, water_density, water_viscosity)));
}

}  // namespace
}  // namespace quicksand::drag
