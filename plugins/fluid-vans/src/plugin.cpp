// Plugin "fluid_vans": the volume-averaged incompressible fluid of the reference paper.
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"
#include "vans_incompressible.hpp"

namespace quicksand::vans {
namespace {

void register_into(Registrar& r) {
  r.add<FluidSolver, VansIncompressible>(
      {"vans_incompressible", "locally volume-averaged incompressible fluid with implicit interphase drag",
       plugin_schemas::schema("fluid/vans_incompressible"),
       {"Anderson, T. B., Jackson, R. (1967) Ind. Eng. Chem. Fundam. 6:527-539",
        "Kafui, K. D., Thornton, C., Adams, M. J. (2002) Chem. Eng. Sci. 57:2395-2410"}});
}

const PluginDescriptor descriptor = make_plugin_descriptor("fluid_vans", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace quicksand::vans

QUICKSAND_EXPORT_PLUGIN(quicksand::vans::descriptor)
