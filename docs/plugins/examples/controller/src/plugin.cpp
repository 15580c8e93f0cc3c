// The example controller plugin: one type, controller.plate_force_ramp (docs/plugins.md).
#include "plate_force_ramp.hpp"
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"

namespace example_controller {
namespace {

void register_into(quicksand::Registrar& r) {
  r.add<quicksand::BoundaryController, PlateForceRamp>(
      {"plate_force_ramp",
       "ramps a plate's external force linearly to a final value",
       quicksand::plugin_schemas::schema("controller/plate_force_ramp"),
       {}});
}

const quicksand::PluginDescriptor descriptor = quicksand::make_plugin_descriptor(
    "example_controller", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace example_controller

QUICKSAND_EXPORT_PLUGIN(example_controller::descriptor)
