#pragma once
#include <cstdint>

#include <boost/dll/alias.hpp>

#include "quicksand/abi.hpp"

namespace quicksand {

class Registrar;

/// What a plugin library exports, once, under the alias `quicksand_plugin` (Boost.DLL). The first
/// member is the ABI version so that a mismatch is detected before anything else is read.
struct PluginDescriptor {
  std::uint32_t abi_version;          ///< QUICKSAND_ABI_VERSION the plugin was compiled with
  const char* build_tag;              ///< QUICKSAND_BUILD_TAG the plugin was compiled with
  const char* name;                   ///< plugin name, lower_snake_case, unique among plugins
  const char* version;                ///< plugin version, "major.minor.patch"
  void (*register_into)(Registrar&);  ///< adds the plugin's types; called once per framework
};

/// Builds a descriptor stamped with the ABI version and build tag of the calling translation unit.
constexpr PluginDescriptor make_plugin_descriptor(const char* name, const char* version,
                                                  void (*register_into)(Registrar&)) {
  return PluginDescriptor{QUICKSAND_ABI_VERSION, QUICKSAND_BUILD_TAG, name, version, register_into};
}

}  // namespace quicksand

/// Exports `descriptor` (a namespace-scope PluginDescriptor) as the plugin's entry point.
#define QUICKSAND_EXPORT_PLUGIN(descriptor) BOOST_DLL_ALIAS(descriptor, quicksand_plugin)
