// The template plugin: copy this folder to start a plugin of your own (docs/plugins.md).
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"
#include "template_energy.hpp"

namespace template_plugin {
namespace {

// Called once by each framework that loads the plugin: register every type explicitly.
void register_into(quicksand::Registrar& r) {
  r.add<quicksand::AnalysisProbe, TemplateEnergy>(
      {"template_energy", "energy budget of the free particles (CSV)",
       quicksand::plugin_schemas::schema("probe/template_energy"), {}});
}

const quicksand::PluginDescriptor descriptor =
    quicksand::make_plugin_descriptor("template", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace template_plugin

QUICKSAND_EXPORT_PLUGIN(template_plugin::descriptor)
