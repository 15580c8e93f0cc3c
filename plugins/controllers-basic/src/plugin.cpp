// Plugin "controllers_basic": controllers of the whole system (gravity and friction schedules).
#include "friction_schedule.hpp"
#include "gravity_schedule.hpp"
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"

namespace quicksand::controllers {
namespace {

void register_into(Registrar& r) {
  r.add<BoundaryController, GravitySchedule>({"gravity_schedule", "gravity as a piecewise-linear function of time",
                                              plugin_schemas::schema("controller/gravity_schedule"), {}});
  r.add<BoundaryController, FrictionSchedule>({"friction_schedule", "a material's friction as a piecewise-linear function of time",
                                               plugin_schemas::schema("controller/friction_schedule"), {}});
}

const PluginDescriptor descriptor =
    make_plugin_descriptor("controllers_basic", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace quicksand::controllers

QUICKSAND_EXPORT_PLUGIN(quicksand::controllers::descriptor)
