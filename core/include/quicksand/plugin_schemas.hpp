#pragma once
#include <string_view>

namespace quicksand::plugin_schemas {

/// The text of the schema "<family>/<type>" embedded into this plugin by quicksand_add_plugin
/// (empty when the plugin embeds no such schema). Defined in each plugin, hidden from others.
std::string_view schema(std::string_view key);

}  // namespace quicksand::plugin_schemas
