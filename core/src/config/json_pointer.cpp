#include "quicksand/config/json_pointer.hpp"

namespace quicksand {

std::string pointer_append(const std::string& pointer, const std::string& token) {
  std::string escaped;
  for (char c : token) {
    if (c == '~')
      escaped += "~0";
    else if (c == '/')
      escaped += "~1";
    else
      escaped += c;
  }
  return pointer + "/" + escaped;
}

const nlohmann::json* value_at(const nlohmann::json& doc, const std::string& pointer) {
  try {
    const nlohmann::json::json_pointer p(pointer);
    return doc.contains(p) ? &doc.at(p) : nullptr;
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

const nlohmann::json& resolve_ref(const nlohmann::json& root, const nlohmann::json& schema) {
  const nlohmann::json* s = &schema;
  for (int depth = 0; depth < 16 && s->is_object() && s->contains("$ref"); ++depth) {
    const auto ref = (*s)["$ref"].get<std::string>();
    if (!ref.starts_with("#")) break;
    const auto* target = value_at(root, ref.substr(1));
    if (!target) break;
    s = target;
  }
  return *s;
}

namespace {
const nlohmann::json* child_schema(const nlohmann::json& root, const nlohmann::json& schema,
                                   const std::string& token) {
  const auto& s = resolve_ref(root, schema);
  if (!s.is_object()) return nullptr;
  if (s.contains("properties") && s["properties"].contains(token)) return &s["properties"][token];
  if (s.contains("items") && s["items"].is_object()) return &s["items"];
  if (s.contains("additionalProperties") && s["additionalProperties"].is_object())
    return &s["additionalProperties"];
  return nullptr;
}
}  // namespace

std::vector<std::string> pointer_tokens(const std::string& pointer) {
  std::vector<std::string> tokens;
  nlohmann::json::json_pointer p(pointer);
  for (; !p.empty(); p.pop_back()) tokens.insert(tokens.begin(), p.back());
  return tokens;
}

const nlohmann::json* subschema_at(const nlohmann::json& root, const std::string& pointer) {
  const nlohmann::json* s = &root;
  for (const auto& token : pointer_tokens(pointer)) {
    s = child_schema(root, *s, token);
    if (!s) return nullptr;
  }
  return &resolve_ref(root, *s);
}

}  // namespace quicksand
