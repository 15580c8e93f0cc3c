// The example drag law against closed forms: Stokes drag 3 pi mu d without slip, and the
// free-molecular limit f -> 3 pi mu d / (Kn (A1 + A2)) of a very small sphere.
#include <numbers>

#include "quicksand/interfaces/drag_law.hpp"
#include "quicksand/testing/plugin_test.hpp"
#include "src/stokes_cunningham_kernel.hpp"

namespace {

namespace qt = quicksand::plugin_test;
constexpr double pi = std::numbers::pi;

TEST(StokesCunningham, SchemaMatchesCode) { qt::expect_schemas_match_code(qt::LoadedPlugin()); }

TEST(StokesCunningham, WithoutSlipItIsStokesDrag) {
  const qt::LoadedPlugin plugin;
  const auto law = plugin.create<quicksand::DragLaw>("stokes_cunningham");  // mean_free_path 0
  const double mu = 1e-3, d = 1e-4;  // water, a 100 um sphere
  for (double slip : {0.0, 1e-4, 1e-2}) {
    const double f = law->coefficient({0.6, d, slip, 1000.0, mu});
    QUICKSAND_EXPECT_WITHIN_RELATIVE(
        f, 3 * pi * mu * d, 1e-15,
        "Stokes: f = 3 pi mu d for any slip speed and fluid fraction; rounding only");
  }
}

TEST(StokesCunningham, VerySmallSpheresReachTheFreeMolecularLimit) {
  const qt::LoadedPlugin plugin;
  const double lambda = 6.8e-8, d = 1e-10, mu = 1.8e-5;  // air; Kn = 1360
  const auto law =
      plugin.create<quicksand::DragLaw>("stokes_cunningham", {{"mean_free_path", lambda}});
  const double kn = 2 * lambda / d;
  const double f = law->coefficient({1.0, d, 0.0, 1.2, mu});
  QUICKSAND_EXPECT_WITHIN_RELATIVE(
      f, 3 * pi * mu * d / (kn * (1.257 + 0.400)), 2e-3,
      "C_c = 1 + Kn (A1 + A2 e^(-A3/Kn)) = Kn (A1 + A2) (1 + O(1/Kn)), 1/Kn = 7e-4");
  EXPECT_DOUBLE_EQ(example_drag::cunningham_correction(0.0, d), 1.0);
}

}  // namespace
