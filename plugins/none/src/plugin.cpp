// Plugin "none": the default of every single-object family, so the loop never tests for null.
#include "no_contact.hpp"
#include "no_coupling.hpp"
#include "no_drag.hpp"
#include "no_fluid.hpp"
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"

namespace quicksand::none {
namespace {

void register_into(Registrar& r) {
  r.add<ContactModel, NoContact>(
      {"none", "no contact forces (particles pass through each other)", plugin_schemas::schema("contact/none"), {}});
  r.add<DragLaw, NoDrag>({"none", "no drag", plugin_schemas::schema("drag/none"), {}});
  r.add<FluidSolver, NoFluid>({"none", "no pore fluid (dry run)", plugin_schemas::schema("fluid/none"), {}});
  r.add<ParticleGridCoupling, NoCoupling>(
      {"none", "no particle-grid exchange", plugin_schemas::schema("coupling/none"), {}});
}

const PluginDescriptor descriptor = make_plugin_descriptor("none", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace quicksand::none

QUICKSAND_EXPORT_PLUGIN(quicksand::none::descriptor)
