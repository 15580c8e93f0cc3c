// The example drag-law plugin: one type, drag.stokes_cunningham (docs/plugins.md).
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"
#include "stokes_cunningham.hpp"

namespace example_drag {
namespace {

void register_into(quicksand::Registrar& r) {
  r.add<quicksand::DragLaw, StokesCunningham>(
      {"stokes_cunningham",
       "Stokes drag with the Cunningham slip correction (creeping flow, dilute)",
       quicksand::plugin_schemas::schema("drag/stokes_cunningham"),
       {"Stokes, G. G. (1851) Trans. Camb. Phil. Soc. 9:8",
        "Cunningham, E. (1910) Proc. R. Soc. Lond. A 83:357",
        "Davies, C. N. (1945) Proc. Phys. Soc. 57:259"}});
}

const quicksand::PluginDescriptor descriptor =
    quicksand::make_plugin_descriptor("example_drag", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace example_drag

QUICKSAND_EXPORT_PLUGIN(example_drag::descriptor)
