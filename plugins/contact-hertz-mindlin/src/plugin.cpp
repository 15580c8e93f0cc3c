// Plugin "contact_hertz_mindlin": the Hertz-Mindlin and linear spring-dashpot contact laws.
#include "hertz_mindlin.hpp"
#include "linear_spring_dashpot.hpp"
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"

namespace quicksand::contact {
namespace {

void register_into(Registrar& r) {
  r.add<ContactModel, HertzMindlin>(
      {"hertz_mindlin", "Hertz normal, Mindlin tangential with Coulomb cap, restitution dashpots",
       plugin_schemas::schema("contact/hertz_mindlin"),
       {"Hertz (1882) J. reine angew. Math. 92:156", "Mindlin (1949) J. Appl. Mech. 16:259",
        "Tsuji, Tanaka & Ishida (1992) Powder Technol. 71:239",
        "Ai, Chen, Rotter & Ooi (2011) Powder Technol. 206:269 (rolling resistance, model A)"}});
  r.add<ContactModel, LinearSpringDashpot>(
      {"linear_spring_dashpot", "linear spring-dashpot with Coulomb cap (MFIX-DEM default)",
       plugin_schemas::schema("contact/linear_spring_dashpot"),
       {"Cundall & Strack (1979) Geotechnique 29:47", "Garg et al. (2012) MFIX-DEM documentation, NETL"}});
}

const PluginDescriptor descriptor =
    make_plugin_descriptor("contact_hertz_mindlin", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace quicksand::contact

QUICKSAND_EXPORT_PLUGIN(quicksand::contact::descriptor)
