// Plugin "probes_basic": analysis probes of particle state.
#include "coordination_probe.hpp"
#include "fabric_probe.hpp"
#include "packing_fraction.hpp"
#include "particle_trace.hpp"
#include "plate_probe.hpp"
#include "stress_probe.hpp"
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"

namespace quicksand::probes {
namespace {

void register_into(Registrar& r) {
  r.add<AnalysisProbe, ParticleTrace>(
      {"particle_trace", "state of chosen particles over time (CSV)", plugin_schemas::schema("probe/particle_trace"), {}});
  r.add<AnalysisProbe, CoordinationProbe>({"coordination", "coordination numbers Z and Z_m (CSV)",
                                           plugin_schemas::schema("probe/coordination"),
                                           {"Thornton (2000) Geotechnique 50:43"}});
  r.add<AnalysisProbe, PlateProbe>(
      {"plates", "motion and contact force of the rigid plates (CSV)", plugin_schemas::schema("probe/plates"), {}});
  r.add<AnalysisProbe, PackingFraction>(
      {"packing_fraction", "solid fraction of a box (CSV)", plugin_schemas::schema("probe/packing_fraction"), {}});
  r.add<AnalysisProbe, FabricProbe>({"fabric", "fabric anisotropy of the contact network: a_c, a_F, a_s, 3-D tensors, rose histograms (CSV)",
                                     plugin_schemas::schema("probe/fabric"),
                                     {"Rothenburg & Bathurst (1989) Geotechnique 39:601", "Ouadfel & Rothenburg (2001) Mech. Mater. 33:201",
                                      "Radjai et al. (1998) Phys. Rev. Lett. 80:61", "Zhao & Guo (2013) Geotechnique 63:695, doi 10.1680/geot.12.P.040"}});
  r.add<AnalysisProbe, StressProbe>({"stress", "Love-Weber average stress of the layer or a box (CSV)", plugin_schemas::schema("probe/stress"),
                                     {"Love (1927); Weber (1966) Bull. Liaison Ponts Chauss. 20:1"}});
}

const PluginDescriptor descriptor = make_plugin_descriptor("probes_basic", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace quicksand::probes

QUICKSAND_EXPORT_PLUGIN(quicksand::probes::descriptor)
