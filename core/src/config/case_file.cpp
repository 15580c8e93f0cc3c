#include "quicksand/config/case_file.hpp"

#include <fmt/format.h>

#include "quicksand/config/json_pointer.hpp"
#include "quicksand/config/json_reader.hpp"
#include "quicksand/errors.hpp"

namespace quicksand {

using nlohmann::json;

namespace {
// Refuses an array index that `doc[pointer] = value` would grow the array to: only an existing
// item or the one just past the end may be set (nlohmann would fill the gap with nulls, so
// "/sources/100000000/x" would allocate 1e8 values).
void check_indices(const json& doc, const Override& o) {
  const json* node = &doc;
  std::string at;
  for (const auto& token : pointer_tokens(o.pointer)) {
    at = pointer_append(at, token);
    const bool numeric = !token.empty() && token.find_first_not_of("0123456789") == std::string::npos;
    const std::size_t size = node && node->is_array() ? node->size() : 0;
    if ((node && node->is_array()) || ((!node || node->is_null()) && numeric)) {
      const bool fits = token == "-" || (numeric && token.size() <= 19 && std::stoull(token) <= size);
      if (!fits)
        throw ConfigError("--set " + printable(o.text), {{printable(at), fmt::format("no item {} in an array of {}", printable(token, 40), size),
                                                          {fmt::format("allowed: an index from 0 to {} ({} or - appends)", size, size)}}});
    }
    if (!node || !node->is_structured()) {
      node = nullptr;
      continue;
    }
    const json* next = nullptr;
    if (node->is_object() && node->contains(token)) next = &(*node)[token];
    if (node->is_array() && numeric && std::stoull(token) < node->size()) next = &(*node)[std::stoull(token)];
    node = next;
  }
}
}  // namespace

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (!text.starts_with("/") || eq == std::string::npos)
    throw ConfigError("--set " + printable(text),
                      {{"", "malformed override", {"expected /json/pointer=VALUE, e.g. /run/duration=0.5"}}});
  Override o{text, text.substr(0, eq), {}};
  try {
    json::json_pointer check(o.pointer);
  } catch (const json::exception& e) {
    throw ConfigError("--set " + printable(text), {{printable(o.pointer), "malformed JSON pointer", {e.what()}}});
  }
  const auto value_text = text.substr(eq + 1);
  auto value = parse_json_value(value_text, "--set " + printable(text), o.pointer);
  o.value = value ? std::move(*value) : json(value_text);  // not JSON: taken as a string
  return o;
}

json read_case_file(const std::filesystem::path& file) { return read_json_file(file, "case file"); }

void apply_overrides(json& doc, const std::vector<Override>& overrides) {
  for (const auto& o : overrides) {
    check_indices(doc, o);
    try {
      doc[json::json_pointer(o.pointer)] = o.value;
    } catch (const json::exception& e) {
      throw ConfigError("--set " + printable(o.text), {{printable(o.pointer), "cannot set this value", {e.what()}}});
    }
  }
}

}  // namespace quicksand
