// The example probe plugin: one type, probe.mean_speed (docs/plugins.md).
#include "mean_speed.hpp"
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"

namespace example_probe {
namespace {

void register_into(quicksand::Registrar& r) {
  r.add<quicksand::AnalysisProbe, MeanSpeed>({"mean_speed",
                                              "mean and largest speed of the free particles (CSV)",
                                              quicksand::plugin_schemas::schema("probe/mean_speed"),
                                              {}});
}

const quicksand::PluginDescriptor descriptor =
    quicksand::make_plugin_descriptor("example_probe", QUICKSAND_PLUGIN_VERSION, &register_into);

}  // namespace
}  // namespace example_probe

QUICKSAND_EXPORT_PLUGIN(example_probe::descriptor)
