// A well-formed plugin of the loader tests.
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"
#include "test_probe.hpp"

namespace {
void register_into(quicksand::Registrar& r) {
  r.add<quicksand::AnalysisProbe, quicksand::test::TestProbe>(
      {"test_probe", "counts samples", quicksand::plugin_schemas::schema("probe/test_probe"), {"Nobody (2026)"}});
}
const quicksand::PluginDescriptor descriptor =
    quicksand::make_plugin_descriptor("test_good", "1.2.3", &register_into);
}  // namespace

QUICKSAND_EXPORT_PLUGIN(descriptor)
