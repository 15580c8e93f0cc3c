#include "quicksand/config/case_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "quicksand/errors.hpp"

namespace quicksand {

using nlohmann::json;

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (!text.starts_with("/") || eq == std::string::npos)
    throw ConfigError("--set " + text,
                      {{"", "malformed override", {"expected /json/pointer=VALUE, e.g. /run/duration=0.5"}}});
  Override o{text, text.substr(0, eq), {}};
  const auto value_text = text.substr(eq + 1);
  o.value = json::parse(value_text, nullptr, /*allow_exceptions=*/false);
  if (o.value.is_discarded()) o.value = value_text;  // not JSON: taken as a string
  try {
    json::json_pointer check(o.pointer);
  } catch (const json::exception& e) {
    throw ConfigError("--set " + text, {{o.pointer, "malformed JSON pointer", {e.what()}}});
  }
  return o;
}

json read_case_file(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string(), {{"", "cannot open the case file", {}}});
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  try {
    return json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw ConfigError(file.string(),
                      {{"", fmt::format("not valid JSON at line {}, column {}", line, column), {e.what()}}});
  }
}

void apply_overrides(json& doc, const std::vector<Override>& overrides) {
  for (const auto& o : overrides) {
    try {
      doc[json::json_pointer(o.pointer)] = o.value;
    } catch (const json::exception& e) {
      throw ConfigError("--set " + o.text, {{o.pointer, "cannot set this value", {e.what()}}});
    }
  }
}

}  // namespace quicksand
