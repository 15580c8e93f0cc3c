// Plugin "fluid_darcy": the compressible Darcy pore-pressure solver.
#include "darcy_compressible.hpp"
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"

namespace quicksand::darcy {
namespace {

void register_into(Registrar& r) {
  r.add<FluidSolver, DarcyCompressible>(
      {"darcy_compressible", "pore-pressure diffusion with a compressible fluid in the deforming packing",
       plugin_schemas::schema("fluid/darcy_compressible"),
       {"Goren, L., Aharonov, E., Sparks, D., Toussaint, R. (2010) J. Geophys. Res. 115, B09216",
        "Goren, L., Aharonov, E., Sparks, D., Toussaint, R. (2011) Pure Appl. Geophys. 168:2289"}});
}

const PluginDescriptor descriptor = make_plugin_descriptor("fluid_darcy", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace quicksand::darcy

QUICKSAND_EXPORT_PLUGIN(quicksand::darcy::descriptor)
