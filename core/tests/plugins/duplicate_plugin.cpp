// Registers a fresh type, then one whose name plugin test_good already registers.
#include "quicksand/interfaces/contact_model.hpp"
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/plugin_schemas.hpp"
#include "quicksand/registrar.hpp"
#include "test_probe.hpp"

namespace {
class Unique final : public quicksand::ContactModel {
 public:
  explicit Unique(quicksand::Parameters&) {}
  std::size_t history_size() const override { return 0; }
  void initialize(const quicksand::SimulationState&) override {}
  void add_forces(quicksand::ContactView&) override {}
};

void register_into(quicksand::Registrar& r) {
  r.add<quicksand::ContactModel, Unique>(
      {"test_unique", "unique", quicksand::plugin_schemas::schema("contact/test_unique"), {}});
  r.add<quicksand::AnalysisProbe, quicksand::test::TestProbe>(
      {"test_probe", "clashes", quicksand::plugin_schemas::schema("probe/test_probe"), {}});
}
const quicksand::PluginDescriptor descriptor =
    quicksand::make_plugin_descriptor("test_duplicate", "1.0.0", &register_into);
}  // namespace

QUICKSAND_EXPORT_PLUGIN(descriptor)
