#include "quicksand/config/case_validator.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "quicksand/config/did_you_mean.hpp"
#include "quicksand/config/json_pointer.hpp"
#include "quicksand/config/schema_check.hpp"
#include "quicksand/errors.hpp"

namespace quicksand::core_schemas {
std::string_view schema(std::string_view key);  // generated from schemas/ at build time
}

namespace quicksand {

using nlohmann::json;

const json& case_schema() {
  static const json schema = json::parse(core_schemas::schema("case"));
  return schema;
}

namespace {

void mark_overrides(std::vector<Diagnostic>& diagnostics, const std::vector<Override>& overrides) {
  for (auto& d : diagnostics)
    for (const auto& o : overrides)
      if (d.pointer == o.pointer || d.pointer.starts_with(o.pointer + "/"))
        d.details.push_back(fmt::format("set by --set {}", o.text));
}

[[noreturn]] void refuse(const std::string& source, std::vector<Diagnostic> diagnostics,
                         const std::vector<Override>& overrides) {
  mark_overrides(diagnostics, overrides);
  throw ConfigError(source, std::move(diagnostics));
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// "searched: A, B" (or that no folder was searched).
std::string searched_line(const std::vector<std::filesystem::path>& searched) {
  std::vector<std::string> folders;
  for (const auto& f : searched) folders.push_back(f.lexically_normal().string());
  return folders.empty() ? "no plugin folder was searched" : "searched: " + join(folders);
}

Diagnostic unknown_type(Family family, const std::string& type, const std::string& pointer,
                        const Registry& registry, const SchemaLibrary& installed,
                        const std::vector<std::filesystem::path>& searched) {
  const auto& t = traits(family);
  if (auto plugin = installed.providing_plugin(family, type)) {
    return {pointer,
            fmt::format("{} \"{}\" is provided by plugin \"{}\", which is not loaded", t.noun, type, *plugin),
            {fmt::format("its library libquicksand_{}.so was not found on the plugin search path", *plugin),
             searched_line(searched),
             "reinstall it, or add its folder to QUICKSAND_PLUGIN_PATH or to the case's \"plugins\""}};
  }
  std::vector<std::string> names;
  for (const auto* r : registry.types(family)) names.push_back(r->name);
  Diagnostic d{pointer, fmt::format("unknown {} \"{}\"", t.noun, type), {}};
  std::vector<std::string> candidates = names;
  for (const auto& n : installed.known_types(family)) candidates.push_back(n);
  if (auto guess = did_you_mean(type, candidates)) d.details.push_back(fmt::format("did you mean \"{}\"?", *guess));
  d.details.push_back(names.empty() ? "no " + std::string(t.noun) + " is registered"
                                    : "available: " + join(names));
  return d;
}

// The family-wide keys of a family object ("type", "every"), from the case schema.
std::vector<std::string> common_keys(Family family) {
  const auto& t = traits(family);
  const std::string slot = "/" + std::string(t.case_key) + (t.is_list ? "/0" : "");
  std::vector<std::string> keys;
  if (const json* s = subschema_at(case_schema(), slot); s && s->contains("properties"))
    for (const auto& [k, v] : (*s)["properties"].items()) keys.push_back(k);
  return keys;
}

// Document order of two JSON pointers: token by token, array indices as numbers.
bool comes_before(const std::string& a, const std::string& b) {
  const auto ta = pointer_tokens(a), tb = pointer_tokens(b);
  for (std::size_t i = 0; i < ta.size() && i < tb.size(); ++i) {
    if (ta[i] == tb[i]) continue;
    const bool na = !ta[i].empty() && ta[i].find_first_not_of("0123456789") == std::string::npos;
    const bool nb = !tb[i].empty() && tb[i].find_first_not_of("0123456789") == std::string::npos;
    if (na && nb && ta[i].size() != tb[i].size()) return ta[i].size() < tb[i].size();
    return ta[i] < tb[i];
  }
  return ta.size() < tb.size();
}

// A family object whose own shape the case schema refused (not an object, no string "type") has
// no parameters to check: its structural report says what is wrong.
bool has_type_name(const json& object) {
  return object.is_object() && object.contains("type") && object["type"].is_string();
}

struct Resolver {
  const Registry& registry;
  const SchemaLibrary& installed;
  const std::vector<std::filesystem::path>& searched;
  json& resolved;
  std::vector<Diagnostic> diagnostics;
  std::vector<ModelSelection> models;

  // Every problem of the type's parameters, all found: the schema's, then the references to
  // /materials (checked on the parameters with their defaults, as the model will see them).
  std::vector<Diagnostic> parameter_problems(const RegisteredType& registered, json& params,
                                             const std::string& pointer) const {
    auto found = check_against_schema(registered.schema, params, pointer);
    json with_defaults = params;
    fill_defaults(registered.schema, with_defaults);
    const auto references = check_references(registered.schema, with_defaults, pointer, resolved);
    found.insert(found.end(), references.begin(), references.end());
    if (found.empty()) params = std::move(with_defaults);
    return found;
  }

  void model(Family family, json& object, const std::string& pointer) {
    if (!has_type_name(object)) return;
    const auto type = object.at("type").get<std::string>();
    const RegisteredType* registered = registry.find(family, type);
    if (!registered) {
      diagnostics.push_back(unknown_type(family, type, pointer + "/type", registry, installed, searched));
      return;
    }
    json common = json::object(), params = json::object();
    const auto keys = common_keys(family);
    for (const auto& [k, v] : object.items())
      (std::find(keys.begin(), keys.end(), k) != keys.end() ? common : params)[k] = v;
    const auto found = parameter_problems(*registered, params, pointer);
    if (!found.empty()) {
      diagnostics.insert(diagnostics.end(), found.begin(), found.end());
      return;
    }
    if (std::find(keys.begin(), keys.end(), "every") != keys.end() && !common.contains("every"))
      if (const json* every = value_at(resolved, "/run/output/every")) common["every"] = *every;
    object = common;
    object.update(params);
    models.push_back({family, pointer, type, std::move(common), std::move(params)});
  }

  void family(Family family) {
    const auto& t = traits(family);
    const std::string key(t.case_key);
    if (!t.is_list) {
      if (!resolved.contains(key)) resolved[key] = {{"type", std::string(t.default_type)}};
      model(family, resolved[key], "/" + key);
      return;
    }
    if (!resolved.contains(key)) resolved[key] = json::array();
    if (!resolved[key].is_array()) return;  // the structural report says so
    for (std::size_t i = 0; i < resolved[key].size(); ++i)
      model(family, resolved[key][i], "/" + key + "/" + std::to_string(i));
  }
};

}  // namespace

std::vector<Diagnostic> case_structure_problems(const json& doc) {
  if (!doc.is_object()) return {{"", "a case must be a JSON object", {}}};
  auto diagnostics = check_against_schema(case_schema(), doc, "");
  const auto references = check_references(case_schema(), doc, "", doc);
  diagnostics.insert(diagnostics.end(), references.begin(), references.end());
  return diagnostics;
}

void check_case_structure(const json& doc, const std::string& source,
                          const std::vector<Override>& overrides) {
  auto diagnostics = case_structure_problems(doc);
  if (!diagnostics.empty()) refuse(source, std::move(diagnostics), overrides);
}

ValidatedCase resolve_case(const json& doc, const std::string& source, const Registry& registry,
                           const SchemaLibrary& installed, const std::vector<Override>& overrides,
                           std::vector<Diagnostic> earlier, const std::vector<std::filesystem::path>& searched) {
  if (!doc.is_object()) refuse(source, {{"", "a case must be a JSON object", {}}}, overrides);
  auto structure = case_structure_problems(doc);
  ValidatedCase out{doc, {}};
  fill_defaults(case_schema(), out.resolved);
  Resolver resolver{registry, installed, searched, out.resolved, {}, {}};
  // Sources first: they create what the other models act on.
  resolver.family(Family::particle_source);
  for (Family family : all_families)
    if (family != Family::particle_source) resolver.family(family);
  std::vector<Diagnostic> all = std::move(earlier);
  all.insert(all.end(), structure.begin(), structure.end());
  all.insert(all.end(), resolver.diagnostics.begin(), resolver.diagnostics.end());
  if (!all.empty()) {
    std::stable_sort(all.begin(), all.end(),
                     [](const Diagnostic& a, const Diagnostic& b) { return comes_before(a.pointer, b.pointer); });
    refuse(source, std::move(all), overrides);
  }
  out.models = std::move(resolver.models);
  return out;
}

}  // namespace quicksand
