#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace quicksand {

/// Appends one reference token to a JSON pointer (RFC 6901 escaping of '~' and '/').
std::string pointer_append(const std::string& pointer, const std::string& token);
/// The unescaped reference tokens of `pointer` ("/a/0" -> {"a", "0"}).
std::vector<std::string> pointer_tokens(const std::string& pointer);
/// The JSON value at `pointer` in `doc`, or nullptr when absent.
const nlohmann::json* value_at(const nlohmann::json& doc, const std::string& pointer);
/// The sub-schema describing the value at `pointer`, following properties, items,
/// additionalProperties and local "$ref"s of `root`; nullptr when the schema says nothing.
const nlohmann::json* subschema_at(const nlohmann::json& root, const std::string& pointer);
/// Resolves a local "$ref" ("#/definitions/x") of `schema` within `root` (no-op without one).
const nlohmann::json& resolve_ref(const nlohmann::json& root, const nlohmann::json& schema);

}  // namespace quicksand
