// Plugin "io_vtk": VTK XML output that ParaView opens.
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"
#include "vtk_writer.hpp"

namespace quicksand::io {
namespace {

void register_into(Registrar& r) {
  r.add<Writer, VtkWriter>({"vtk", "particles and contact force chains as VTK XML PolyData (.vtp, .pvd)",
                            plugin_schemas::schema("writer/vtk"), {}});
}

const PluginDescriptor descriptor = make_plugin_descriptor("io_vtk", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace quicksand::io

QUICKSAND_EXPORT_PLUGIN(quicksand::io::descriptor)
