#include "editor_schema.hpp"

#include <string>
#include <vector>

#include "quicksand/config/case_validator.hpp"
#include "quicksand/config/json_pointer.hpp"

namespace quicksand::cli {

using nlohmann::json;

namespace {

// A type's schema moved to #/definitions/KEY: its "#/..." references point inside it again.
void rebase_references(json& schema, const std::string& key) {
  if (schema.is_object()) {
    for (auto& [k, v] : schema.items()) {
      if (k == "$ref" && v.is_string() && v.get<std::string>().starts_with("#"))
        v = "#/definitions/" + key + v.get<std::string>().substr(1);
      else
        rebase_references(v, key);
    }
  } else if (schema.is_array()) {
    for (auto& item : schema) rebase_references(item, key);
  }
}

// The family's slot in the case schema: the object itself, or the items of its list.
json& slot(json& schema, Family family) {
  const auto& t = traits(family);
  json& property = schema["properties"][std::string(t.case_key)];
  return t.is_list ? property["items"] : property;
}

// A type's schema as one family object sees it: the type's parameters beside the family-wide
// keys of `common` (the case schema's definition for the slot), "type" fixed to its name.
json type_definition(const RegisteredType& type, const json& common, const std::string& key) {
  json schema = type.schema;
  schema.erase("$schema");
  schema.erase("$id");
  rebase_references(schema, key);
  if (!schema.contains("properties")) schema["properties"] = json::object();
  const json common_properties = common.value("properties", json::object());
  for (const auto& [k, v] : common_properties.items())
    if (!schema["properties"].contains(k)) schema["properties"][k] = v;
  schema["properties"]["type"] = {
      {"const", type.name},
      {"description", common.at("properties").at("type").value("description", "")}};
  schema["type"] = "object";
  return schema;
}

// The choice on "type" for one family, with one definition per registered type.
json family_choice(json& schema, Family family, const Registry& registry) {
  const json common = resolve_ref(schema, slot(schema, family));
  json names = json::array(), cases = json::array();
  for (const auto* type : registry.types(family)) {
    const std::string key = std::string(traits(family).schema_folder) + "." + type->name;
    schema["definitions"][key] = type_definition(*type, common, key);
    names.push_back(type->name);
    cases.push_back(
        {{"if", {{"properties", {{"type", {{"const", type->name}}}}}, {"required", {"type"}}}},
         {"then", {{"$ref", "#/definitions/" + key}}}});
  }
  json choice = common;
  choice["type"] = "object";
  choice["properties"]["type"]["enum"] = names;
  choice["allOf"] = cases;
  return choice;
}

}  // namespace

json editor_case_schema(const Registry& registry) {
  json schema = case_schema();
  schema["$schema"] = "http://json-schema.org/draft-07/schema#";
  schema["title"] =
      schema.value("title", "Quicksand case") + ", with every registered type's parameters";
  for (Family family : all_families) {
    const std::string key = std::string(traits(family).schema_folder) + "_choice";
    json choice = family_choice(schema, family, registry);
    const json description =
        schema["properties"][std::string(traits(family).case_key)].value("description", "");
    choice["description"] = description;
    schema["definitions"][key] = std::move(choice);
    slot(schema, family) = {{"$ref", "#/definitions/" + key}};
    // Validators ignore a "$ref"'s siblings; editors show the description.
    if (!traits(family).is_list) slot(schema, family)["description"] = description;
  }
  return schema;
}

}  // namespace quicksand::cli
