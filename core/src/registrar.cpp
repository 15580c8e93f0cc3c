#include "quicksand/registrar.hpp"

#include <fmt/format.h>

#include "quicksand/errors.hpp"

namespace quicksand {

Registrar::Registrar(std::shared_ptr<const PluginInfo> plugin, std::shared_ptr<const void> library)
    : plugin_(std::move(plugin)), library_(std::move(library)) {}

void Registrar::add_erased(Family family, TypeSpec spec, Factory factory) {
  const auto where = fmt::format("plugin \"{}\" ({}), {} \"{}\"", plugin_->name,
                                 plugin_->library_path, traits(family).noun, spec.name);
  if (spec.schema.empty())
    throw PluginError(fmt::format("{}: registered without a schema\n  embed "
                                  "schemas/{}/{}.schema.json with quicksand_add_plugin(SCHEMAS ...)",
                                  where, traits(family).schema_folder, spec.name));
  nlohmann::json schema;
  try {
    schema = nlohmann::json::parse(spec.schema);
  } catch (const nlohmann::json::parse_error& e) {
    throw PluginError(fmt::format("{}: its schema is not valid JSON: {}", where, e.what()));
  }
  const auto declared = schema.value("x-plugin", std::string{});
  if (declared != plugin_->name)
    throw PluginError(fmt::format("{}: its schema says \"x-plugin\": \"{}\"\n  set it to \"{}\"",
                                  where, declared, plugin_->name));
  staged_.push_back(RegisteredType{library_, family, std::move(spec.name), std::move(spec.summary),
                               std::move(schema), std::move(spec.citations), plugin_,
                               std::move(factory)});
}

}  // namespace quicksand
