// Claims an ABI version the core does not have.
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/registrar.hpp"

namespace {
void register_into(quicksand::Registrar&) {}
const quicksand::PluginDescriptor descriptor{QUICKSAND_ABI_VERSION + 1, QUICKSAND_BUILD_TAG, "test_wrong_abi",
                                             "1.0.0", &register_into};
}  // namespace

QUICKSAND_EXPORT_PLUGIN(descriptor)
