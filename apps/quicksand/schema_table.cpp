#include "schema_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "quicksand/config/json_pointer.hpp"
#include "quicksand/config/schema_check.hpp"

namespace quicksand::cli {

using nlohmann::json;

namespace {

struct Row {
  std::string key, default_value, allowed, description;
};

// One row per property, nested objects flattened to "a/b" keys.
void collect(const json& root, const json& schema_in, const std::string& prefix, std::vector<Row>& rows) {
  const json& schema = resolve_ref(root, schema_in);
  if (!schema.contains("properties")) return;
  const auto required = schema.value("required", json::array());
  for (const auto& [key, prop_in] : schema["properties"].items()) {
    const json& prop = resolve_ref(root, prop_in);
    const std::string name = prefix.empty() ? key : prefix + "/" + key;
    const bool is_required = std::find(required.begin(), required.end(), key) != required.end();
    std::string def = prop.contains("default") ? prop["default"].dump() : (is_required ? "(required)" : "-");
    // A "$ref" property may carry its own description beside the reference.
    const std::string description = prop_in.value("description", prop.value("description", ""));
    rows.push_back({name, def, describe_allowed(prop), description});
    if (prop.value("type", "") == "object") collect(root, prop, name, rows);
    if (prop.contains("additionalProperties") && prop["additionalProperties"].is_object())
      collect(root, prop["additionalProperties"], name + "/<name>", rows);
    if (prop.contains("items") && prop["items"].is_object()) collect(root, prop["items"], name + "/<i>", rows);
  }
}

}  // namespace

std::string parameter_text(const json& schema) {
  std::vector<Row> rows;
  collect(schema, schema, "", rows);
  if (rows.empty()) return "  (no parameters)\n";
  std::size_t wk = 3, wd = 7;
  for (const auto& r : rows) {
    wk = std::max(wk, r.key.size());
    wd = std::max(wd, r.default_value.size());
  }
  std::string out = fmt::format("  {:<{}}  {:<{}}  {}\n", "key", wk, "default", wd, "allowed");
  for (const auto& r : rows) {
    out += fmt::format("  {:<{}}  {:<{}}  {}\n", r.key, wk, r.default_value, wd, r.allowed);
    if (!r.description.empty()) out += fmt::format("  {:<{}}  {}\n", "", wk + wd + 2, r.description);
  }
  return out;
}

std::string parameter_markdown(const json& schema) {
  std::vector<Row> rows;
  collect(schema, schema, "", rows);
  if (rows.empty()) return "No parameters.\n";
  std::string out = "| key | default | allowed | description |\n|---|---|---|---|\n";
  for (const auto& r : rows)
    out += fmt::format("| `{}` | `{}` | {} | {} |\n", r.key, r.default_value, r.allowed, r.description);
  return out;
}

}  // namespace quicksand::cli
