// The example probe in a run through the installed CLI: spheres released from rest without
// contacts fall freely, so at every sample the mean speed is g t.
#include "quicksand/testing/plugin_test.hpp"

namespace {

namespace qt = quicksand::plugin_test;

TEST(MeanSpeed, SchemaMatchesCode) { qt::expect_schemas_match_code(qt::LoadedPlugin()); }

TEST(MeanSpeed, FreeFallFromRestHasMeanSpeedGt) {
  const nlohmann::json doc = {
      {"run", {{"duration", 0.02}, {"gravity", {0, 0, -9.81}}, {"output", {{"every", 0.002}}}}},
      {"materials",
       {{"glass",
         {{"density", 2500},
          {"youngs_modulus", 1e8},
          {"poisson_ratio", 0.23},
          {"friction", 0.5},
          {"restitution", 0.9}}}}},
      {"sources",
       {{{"type", "lattice"},
         {"material", "glass"},
         {"diameter", 0.001},
         {"counts", {3, 3, 3}},
         {"spacing", 0.0012},
         {"lower", {0, 0, 0.01}}}}},
      {"probes", {{{"type", "mean_speed"}, {"every", 0.002}}}}};
  const auto run = qt::run_case(doc, qt::work_dir(""));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto t = qt::csv_column(run.output / "mean_speed.csv", "time_s");
  const auto v = qt::csv_column(run.output / "mean_speed.csv", "mean_speed_m_per_s");
  ASSERT_GE(t.size(), 10u);
  for (std::size_t k = 0; k < t.size(); ++k)
    QUICKSAND_EXPECT_WITHIN(
        v[k], 9.81 * t[k], 1e-9,
        "velocity Verlet integrates constant gravity exactly (v = g t); the time column "
        "is printed to 10 digits, 1e-12 s, and rounding adds far less");
}

}  // namespace
