#include "quicksand/config/schema_check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "quicksand/config/did_you_mean.hpp"
#include "quicksand/config/json_pointer.hpp"

namespace quicksand {

using nlohmann::json;

namespace {

// valijson reports a place as {"<root>", "[run]", "[0]"}: turn it into "/run/0".
std::string pointer_from_context(const std::vector<std::string>& context) {
  std::string pointer;
  for (const auto& part : context) {
    if (part == "<root>") continue;
    std::string token = part;
    if (token.size() >= 2 && token.front() == '[' && token.back() == ']')
      token = token.substr(1, token.size() - 2);
    pointer = pointer_append(pointer, token);
  }
  return pointer;
}

// The text between the last pair of single quotes of a valijson description.
std::string quoted_name(const std::string& description) {
  const auto close = description.rfind('\'');
  if (close == std::string::npos || close == 0) return {};
  const auto open = description.rfind('\'', close - 1);
  if (open == std::string::npos) return {};
  return description.substr(open + 1, close - open - 1);
}

std::vector<std::string> property_names(const json& schema) {
  std::vector<std::string> names;
  if (schema.is_object() && schema.contains("properties"))
    for (const auto& [k, v] : schema["properties"].items()) names.push_back(k);
  return names;
}

std::string join(const std::vector<std::string>& items, std::string_view sep = ", ") {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += sep;
    out += item;
  }
  return out;
}

std::string json_type_name(const json& v) {
  if (v.is_number_integer()) return "integer";
  if (v.is_number()) return "number";
  return v.type_name();
}

bool type_matches(const json& schema_type, const json& v) {
  auto one = [&](const std::string& t) {
    if (t == "number") return v.is_number();
    if (t == "integer") return v.is_number_integer() || (v.is_number_float() &&
                                                         v.get<double>() == static_cast<double>(static_cast<long long>(v.get<double>())));
    if (t == "string") return v.is_string();
    if (t == "boolean") return v.is_boolean();
    if (t == "array") return v.is_array();
    if (t == "object") return v.is_object();
    if (t == "null") return v.is_null();
    return true;
  };
  if (schema_type.is_string()) return one(schema_type.get<std::string>());
  if (schema_type.is_array())
    return std::any_of(schema_type.begin(), schema_type.end(),
                       [&](const json& t) { return one(t.get<std::string>()); });
  return true;
}

bool in_range(const json& schema, double x) {
  if (schema.contains("minimum") && x < schema["minimum"].get<double>()) return false;
  if (schema.contains("maximum") && x > schema["maximum"].get<double>()) return false;
  if (schema.contains("exclusiveMinimum") && x <= schema["exclusiveMinimum"].get<double>())
    return false;
  if (schema.contains("exclusiveMaximum") && x >= schema["exclusiveMaximum"].get<double>())
    return false;
  return true;
}

std::vector<std::string> enum_strings(const json& schema) {
  std::vector<std::string> out;
  for (const auto& e : schema["enum"])
    if (e.is_string()) out.push_back(e.get<std::string>());
  return out;
}

Diagnostic unknown_key(const std::string& object_pointer, const std::string& key, const json* sub) {
  Diagnostic d{pointer_append(object_pointer, key), fmt::format("unknown key \"{}\"", key), {}};
  const auto names = sub ? property_names(*sub) : std::vector<std::string>{};
  if (auto guess = did_you_mean(key, names)) d.details.push_back(fmt::format("did you mean \"{}\"?", *guess));
  d.details.push_back(names.empty() ? "this object takes no keys"
                                    : fmt::format("allowed keys: {}", join(names)));
  return d;
}

// Every key of the object at `object_pointer` that its schema does not name: valijson reports only
// the first of them.
std::vector<Diagnostic> unknown_keys(const std::string& object_pointer, const json* object, const json* sub) {
  if (!object || !object->is_object()) return {unknown_key(object_pointer, "", sub)};
  std::vector<Diagnostic> out;
  for (const auto& [key, value] : object->items()) {
    if (sub && sub->contains("properties") && (*sub)["properties"].contains(key)) continue;
    bool patterned = false;
    if (sub && sub->contains("patternProperties"))
      for (const auto& [pattern, p] : (*sub)["patternProperties"].items())
        patterned = patterned || std::regex_search(key, std::regex(pattern));
    if (!patterned) out.push_back(unknown_key(object_pointer, key, sub));
  }
  return out;
}

Diagnostic missing_key(const std::string& object_pointer, const std::string& key, const json* sub,
                       const json& root) {
  Diagnostic d{pointer_append(object_pointer, key), fmt::format("missing required key \"{}\"", key), {}};
  if (sub && sub->contains("properties") && (*sub)["properties"].contains(key))
    d.details.push_back(
        fmt::format("allowed: {}", describe_allowed(resolve_ref(root, (*sub)["properties"][key]))));
  return d;
}

Diagnostic bad_value(const std::string& pointer, const json& value, const json& sub,
                     const std::string& fallback) {
  const std::string shown = value.dump();
  const std::string allowed = fmt::format("allowed: {}", describe_allowed(sub));
  if (sub.contains("type") && !type_matches(sub["type"], value))
    return {pointer, fmt::format("wrong type: got {} {}", json_type_name(value), shown), {allowed}};
  if (sub.contains("enum") && std::find(sub["enum"].begin(), sub["enum"].end(), value) == sub["enum"].end()) {
    Diagnostic d{pointer, fmt::format("value {} is not one of the allowed values", shown), {allowed}};
    if (value.is_string())
      if (auto guess = did_you_mean(value.get<std::string>(), enum_strings(sub)))
        d.details.push_back(fmt::format("did you mean \"{}\"?", *guess));
    return d;
  }
  if (sub.contains("const") && sub["const"] != value)
    return {pointer, fmt::format("value {} is not allowed here", shown), {allowed}};
  if (value.is_number() && !in_range(sub, value.get<double>()))
    return {pointer, fmt::format("value {} is out of range", shown), {allowed}};
  if (value.is_array() && ((sub.contains("minItems") && value.size() < sub["minItems"].get<std::size_t>()) ||
                           (sub.contains("maxItems") && value.size() > sub["maxItems"].get<std::size_t>())))
    return {pointer, fmt::format("wrong number of items: got {}", value.size()), {allowed}};
  return {pointer, fallback, {fmt::format("value: {}", shown), allowed}};
}

// A bound as written in a schema: 1e+06, not 1000000.0.
std::string number_text(const json& n) { return n.is_number_float() ? fmt::format("{:g}", n.get<double>()) : n.dump(); }

// valijson matches "pattern" with std::regex, whose matcher recurses once per character: a string
// of some 50 000 characters overflows the stack. Such strings are refused before validation.
constexpr std::size_t most_pattern_length = 255;  // the longest file name Linux allows

void long_pattern_strings(const json& root, const json& schema_in, const json& instance, const std::string& pointer,
                          std::vector<Diagnostic>& out, int depth = 0) {
  const json& schema = resolve_ref(root, schema_in);
  if (!schema.is_object() || depth > 64) return;
  if (schema.contains("pattern") && instance.is_string() && instance.get_ref<const std::string&>().size() > most_pattern_length)
    out.push_back({pointer, fmt::format("a string of {} characters is too long here", instance.get_ref<const std::string&>().size()),
                   {fmt::format("allowed: at most {} characters matching {}", most_pattern_length, schema["pattern"].dump())}});
  if (schema.contains("patternProperties") && instance.is_object())
    for (const auto& [key, value] : instance.items())
      if (key.size() > most_pattern_length)
        out.push_back({pointer, fmt::format("a key of {} characters is too long here", key.size()),
                       {fmt::format("allowed: keys of at most {} characters", most_pattern_length)}});
  for (const char* alternatives : {"oneOf", "anyOf", "allOf"})
    if (schema.contains(alternatives) && schema[alternatives].is_array())
      for (const auto& alternative : schema[alternatives]) long_pattern_strings(root, alternative, instance, pointer, out, depth + 1);
  if (instance.is_object())
    for (const auto& [key, value] : instance.items()) {
      const json* sub = nullptr;
      if (schema.contains("properties") && schema["properties"].contains(key)) sub = &schema["properties"][key];
      else if (schema.contains("additionalProperties") && schema["additionalProperties"].is_object()) sub = &schema["additionalProperties"];
      if (sub) long_pattern_strings(root, *sub, value, pointer_append(pointer, key), out, depth + 1);
    }
  if (instance.is_array() && schema.contains("items") && schema["items"].is_object())
    for (std::size_t i = 0; i < instance.size(); ++i)
      long_pattern_strings(root, schema["items"], instance[i], pointer_append(pointer, std::to_string(i)), out, depth + 1);
}

}  // namespace

std::string describe_allowed(const json& s) {
  std::vector<std::string> parts;
  if (s.contains("enum")) {
    std::vector<std::string> values;
    for (const auto& e : s["enum"]) values.push_back(e.dump());
    return fmt::format("one of {}", join(values));
  }
  if (s.contains("const")) return fmt::format("exactly {}", s["const"].dump());
  if (s.contains("oneOf") && s["oneOf"].is_array()) {  // "a string, or an object"
    std::vector<std::string> options;
    for (const auto& o : s["oneOf"]) options.push_back(describe_allowed(o));
    return join(options, ", or ");
  }
  std::string type = "a value";
  if (s.contains("type")) {
    if (s["type"].is_array()) {
      std::vector<std::string> types;
      for (const auto& t : s["type"]) types.push_back(t.get<std::string>());
      type = join(types, " or ");
    } else {
      const auto t = s["type"].get<std::string>();
      type = (t == "integer" || t == "array" || t == "object") ? "an " + t : "a " + t;
    }
  }
  if (s.contains("exclusiveMinimum")) parts.push_back("> " + number_text(s["exclusiveMinimum"]));
  if (s.contains("minimum")) parts.push_back(">= " + number_text(s["minimum"]));
  if (s.contains("exclusiveMaximum")) parts.push_back("< " + number_text(s["exclusiveMaximum"]));
  if (s.contains("maximum")) parts.push_back("<= " + number_text(s["maximum"]));
  if (s.contains("minItems") && s.contains("maxItems") && s["minItems"] == s["maxItems"]) {
    std::string item = "items";
    if (s.contains("items") && s["items"].contains("type"))
      item = s["items"]["type"].get<std::string>() + "s";
    parts.push_back(fmt::format("of {} {}", s["minItems"].get<int>(), item));
  }
  std::string out = type;
  if (!parts.empty()) out += " " + join(parts, " and ");
  if (s.contains("x-units")) out += fmt::format(" [{}]", s["x-units"].get<std::string>());
  return out;
}

std::vector<Diagnostic> check_against_schema(const json& schema, const json& instance,
                                             const std::string& base_pointer) {
  std::vector<Diagnostic> too_long;
  long_pattern_strings(schema, schema, instance, base_pointer, too_long);
  if (!too_long.empty()) return too_long;
  valijson::Schema compiled;
  valijson::SchemaParser parser;
  valijson::adapters::NlohmannJsonAdapter schema_adapter(schema);
  parser.populateSchema(schema_adapter, compiled);

  valijson::Validator validator;
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(instance);
  if (validator.validate(compiled, target, &results)) return {};

  struct Raw {
    std::string pointer;
    std::string description;
  };
  std::vector<Raw> raw;
  for (const auto& e : results) raw.push_back({pointer_from_context(e.context), e.description});
  // Keep the deepest reports: an error at /run/duration is also reported at /run and at / as
  // "failed to validate". An unknown or a missing key is a problem of its object itself, and is
  // kept whatever is wrong deeper down.
  auto is_ancestor = [](const std::string& a, const std::string& b) {
    return b.size() > a.size() && b.compare(0, a.size(), a) == 0 && (a.empty() || b[a.size()] == '/');
  };
  auto is_key_report = [](const std::string& description) {
    return description.starts_with("Object contains a property that could not be validated") ||
           description.starts_with("Missing required property");
  };
  std::vector<Diagnostic> out;
  std::vector<std::string> seen;
  auto keep = [&](Diagnostic d) {
    d.pointer = base_pointer + d.pointer;
    const auto key = d.pointer + "\n" + d.message;
    if (std::find(seen.begin(), seen.end(), key) != seen.end()) return;
    seen.push_back(key);
    out.push_back(std::move(d));
  };
  for (const auto& r : raw) {
    if (!is_key_report(r.description) &&
        std::any_of(raw.begin(), raw.end(), [&](const Raw& o) { return is_ancestor(r.pointer, o.pointer); }))
      continue;
    const json* sub = subschema_at(schema, r.pointer);
    if (r.description.starts_with("Object contains a property that could not be validated"))
      for (auto& d : unknown_keys(r.pointer, value_at(instance, r.pointer), sub)) keep(std::move(d));
    else if (r.description.starts_with("Missing required property"))
      keep(missing_key(r.pointer, quoted_name(r.description), sub, schema));
    else if (const json* value = value_at(instance, r.pointer); value && sub)
      keep(bad_value(r.pointer, *value, *sub, r.description));
    else
      keep({r.pointer, r.description, {}});
  }
  return out;
}

namespace {
void fill_defaults_in(const json& root, const json& schema_in, json& instance) {
  const json& schema = resolve_ref(root, schema_in);
  if (!schema.is_object()) return;
  if (instance.is_object() && schema.contains("properties")) {
    for (const auto& [key, prop_in] : schema["properties"].items()) {
      const json& prop = resolve_ref(root, prop_in);
      if (!instance.contains(key) && prop.contains("default")) instance[key] = prop["default"];
      if (instance.contains(key)) fill_defaults_in(root, prop, instance[key]);
    }
  }
  if (instance.is_object() && schema.contains("additionalProperties") &&
      schema["additionalProperties"].is_object()) {
    for (auto& [key, value] : instance.items())
      if (!schema.contains("properties") || !schema["properties"].contains(key))
        fill_defaults_in(root, schema["additionalProperties"], value);
  }
  if (instance.is_array() && schema.contains("items") && schema["items"].is_object())
    for (auto& item : instance) fill_defaults_in(root, schema["items"], item);
}

void check_refs_in(const json& root_schema, const json& schema_in, const json& instance,
                   const std::string& pointer, const json& doc, std::vector<Diagnostic>& out) {
  const json& schema = resolve_ref(root_schema, schema_in);
  if (!schema.is_object()) return;
  if (schema.contains("x-ref") && instance.is_string()) {
    const auto table = schema["x-ref"].get<std::string>();
    const auto name = instance.get<std::string>();
    std::vector<std::string> names;
    if (doc.contains(table) && doc[table].is_object())
      for (const auto& [k, v] : doc[table].items()) names.push_back(k);
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      Diagnostic d{pointer, fmt::format("\"{}\" is not in /{}", name, table), {}};
      if (auto guess = did_you_mean(name, names)) d.details.push_back(fmt::format("did you mean \"{}\"?", *guess));
      d.details.push_back(names.empty() ? fmt::format("/{} is empty", table)
                                        : fmt::format("defined in /{}: {}", table, join(names)));
      out.push_back(std::move(d));
    }
  }
  if (instance.is_object() && schema.contains("properties"))
    for (const auto& [key, prop] : schema["properties"].items())
      if (instance.contains(key))
        check_refs_in(root_schema, prop, instance[key], pointer_append(pointer, key), doc, out);
  if (instance.is_array() && schema.contains("items") && schema["items"].is_object())
    for (std::size_t i = 0; i < instance.size(); ++i)
      check_refs_in(root_schema, schema["items"], instance[i], pointer_append(pointer, std::to_string(i)),
                    doc, out);
}
void resolve_paths_in(const json& root, const json& schema_in, json& instance, const std::string& base) {
  const json& schema = resolve_ref(root, schema_in);
  if (!schema.is_object()) return;
  if (schema.value("x-path", false) && instance.is_string()) {
    const std::filesystem::path p = instance.get<std::string>();
    if (p.is_relative()) instance = (std::filesystem::path(base) / p).lexically_normal().string();
  }
  if (instance.is_object() && schema.contains("properties"))
    for (const auto& [key, prop] : schema["properties"].items())
      if (instance.contains(key)) resolve_paths_in(root, prop, instance[key], base);
  if (instance.is_array() && schema.contains("items") && schema["items"].is_object())
    for (auto& item : instance) resolve_paths_in(root, schema["items"], item, base);
}
}  // namespace

void resolve_paths(const json& schema, json& instance, const std::string& base_dir) {
  resolve_paths_in(schema, schema, instance, base_dir);
}

void fill_defaults(const json& schema, json& instance) { fill_defaults_in(schema, schema, instance); }

std::vector<Diagnostic> check_references(const json& schema, const json& instance,
                                         const std::string& base_pointer, const json& root) {
  std::vector<Diagnostic> out;
  check_refs_in(schema, schema, instance, base_pointer, root, out);
  return out;
}

}  // namespace quicksand
