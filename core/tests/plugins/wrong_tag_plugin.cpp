// Claims a build tag the core does not have (as a plugin built with -march=native would).
#include "quicksand/plugin_descriptor.hpp"
#include "quicksand/registrar.hpp"

namespace {
void register_into(quicksand::Registrar&) {}
const quicksand::PluginDescriptor descriptor{QUICKSAND_ABI_VERSION, "gcc-99.0;libstdc++-99;c++202002L;scalar=float",
                                             "test_wrong_tag", "1.0.0", &register_into};
}  // namespace

QUICKSAND_EXPORT_PLUGIN(descriptor)
