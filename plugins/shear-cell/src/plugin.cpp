// Plugin "shear_cell": boundary control and measurement of a sheared, pressurized layer.
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"
#include "layer_profiles_probe.hpp"
#include "rheology_probe.hpp"
#include "servo_normal_stress.hpp"
#include "shear_probe.hpp"
#include "shear_velocity.hpp"

namespace quicksand::shear {
namespace {

void register_into(Registrar& r) {
  r.add<BoundaryController, ServoNormalStress>({"servo_normal_stress", "a plate held at a total normal stress",
                                                plugin_schemas::schema("controller/servo_normal_stress"), {}});
  r.add<BoundaryController, ShearVelocity>({"shear_velocity", "a plate driven along x at a velocity (strain control)",
                                            plugin_schemas::schema("controller/shear_velocity"), {}});
  r.add<BoundaryController, ShearStress>({"shear_stress", "a plate loaded along x by a shear stress (stress control)",
                                          plugin_schemas::schema("controller/shear_stress"), {}});
  r.add<BoundaryController, PorePressure>({"pore_pressure", "the fluid's base pressure as a function of time",
                                           plugin_schemas::schema("controller/pore_pressure"), {}});
  r.add<AnalysisProbe, ShearProbe>({"shear", "shear-run time series and failure onset",
                                    plugin_schemas::schema("probe/shear"),
                                    {"Dorostkar, O., Guyer, R. A., Johnson, P. A., Marone, C., Carmeliet, J. (2017) J. Geophys. Res. Solid Earth 122"}});
  r.add<AnalysisProbe, LayerProfilesProbe>({"layer_profiles", "height profiles of porosity, velocity, strain, dilatancy, permeability, pressure (CSV)",
                                            plugin_schemas::schema("probe/layer_profiles"),
                                            {"Rycroft, C. H., Kamrin, K., Bazant, M. Z. (2009) J. Mech. Phys. Solids 57:828",
                                             "Carman, P. C. (1937) Trans. Inst. Chem. Eng. 15:150"}});
  r.add<AnalysisProbe, RheologyProbe>({"rheology", "shear rate, particle pressure, mu_app, I_v, I (CSV)",
                                       plugin_schemas::schema("probe/rheology"),
                                       {"Boyer, F., Guazzelli, E., Pouliquen, O. (2011) Phys. Rev. Lett. 107:188301",
                                        "GDR MiDi (2004) Eur. Phys. J. E 14:341"}});
}

const PluginDescriptor descriptor = make_plugin_descriptor("shear_cell", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace quicksand::shear

QUICKSAND_EXPORT_PLUGIN(quicksand::shear::descriptor)
