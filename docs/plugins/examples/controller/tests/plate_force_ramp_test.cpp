// The example controller against its closed form: F(t) = F_final t / T during the ramp, F_final
// after it; an unknown plate is refused at /plate before the run.
#include "quicksand/errors.hpp"
#include "quicksand/interfaces/boundary_controller.hpp"
#include "quicksand/testing/plugin_test.hpp"

namespace {

namespace qt = quicksand::plugin_test;

TEST(PlateForceRamp, SchemaMatchesCode) { qt::expect_schemas_match_code(qt::LoadedPlugin()); }

TEST(PlateForceRamp, TheForceFollowsTheRamp) {
  const qt::LoadedPlugin plugin;
  auto ramp = plugin.create<quicksand::BoundaryController>(
      "plate_force_ramp", {{"plate", "top"}, {"force", {0, 2, -10}}, {"ramp_time", 0.01}});
  quicksand::SimulationState state;
  state.plates.resize(2);
  state.plates[0].name = "bottom";
  state.plates[1].name = "top";
  ramp->check(state);
  ramp->initialize(state, quicksand::RunContext{});
  EXPECT_EQ(state.plates[1].external_force[2], 0.0);  // t = 0
  for (double t : {0.0025, 0.005, 0.01, 0.03}) {
    state.step.time = t;
    ramp->apply(state);
    const double s = t < 0.01 ? t / 0.01 : 1.0;
    QUICKSAND_EXPECT_WITHIN(state.plates[1].external_force[2], -10 * s, 1e-13,
                            "F = F_final t / T: one division, one product");
    QUICKSAND_EXPECT_WITHIN(state.plates[1].external_force[1], 2 * s, 1e-14,
                            "F = F_final t / T: one division, one product");
  }
  EXPECT_EQ(state.plates[0].external_force[2], 0.0);  // the other plate is left alone
}

TEST(PlateForceRamp, AnUnknownPlateIsRefusedAtItsPointer) {
  const qt::LoadedPlugin plugin;
  auto ramp = plugin.create<quicksand::BoundaryController>(
      "plate_force_ramp", {{"plate", "lid"}, {"force", {0, 0, -1}}, {"ramp_time", 1}});
  quicksand::SimulationState state;
  state.plates.resize(1);
  state.plates[0].name = "top";
  try {
    ramp->check(state);
    ADD_FAILURE() << "an unknown plate was accepted";
  } catch (const quicksand::ParameterError& e) {
    EXPECT_EQ(e.diagnostic().pointer, "/plate");
  }
}

}  // namespace
