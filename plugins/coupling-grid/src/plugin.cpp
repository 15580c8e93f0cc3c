// Plugin "coupling_grid": particle <-> fluid-grid transfers (volume averaging).
#include "centroid.hpp"
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"
#include "smoothed.hpp"

namespace quicksand::coupling {
namespace {

void register_into(Registrar& r) {
  r.add<ParticleGridCoupling, Centroid>({"centroid", "particle-centroid deposition and interpolation",
                                         plugin_schemas::schema("coupling/centroid"), {}});
  r.add<ParticleGridCoupling, Smoothed>({"smoothed", "hat-kernel deposition and interpolation over a few cells",
                                         plugin_schemas::schema("coupling/smoothed"),
                                         {"Sun, R., Xiao, H. (2015) J. Comput. Phys. 299:207-238"}});
}

const PluginDescriptor descriptor = make_plugin_descriptor("coupling_grid", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace quicksand::coupling

QUICKSAND_EXPORT_PLUGIN(quicksand::coupling::descriptor)
