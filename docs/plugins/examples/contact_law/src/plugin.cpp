// The example contact-law plugin: one type, contact.linear_spring (docs/plugins.md).
#include "linear_spring.hpp"
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"

namespace example_contact {
namespace {

void register_into(quicksand::Registrar& r) {
  r.add<quicksand::ContactModel, LinearSpring>(
      {"linear_spring",
       "frictionless linear spring-dashpot normal contact (its own stiffness)",
       quicksand::plugin_schemas::schema("contact/linear_spring"),
       {"Cundall, P. A. & Strack, O. D. L. (1979) Geotechnique 29:47"}});
}

const quicksand::PluginDescriptor descriptor =
    quicksand::make_plugin_descriptor("example_contact", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace example_contact

QUICKSAND_EXPORT_PLUGIN(example_contact::descriptor)
