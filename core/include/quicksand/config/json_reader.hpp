#pragma once
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace quicksand {

/// The limits of the one JSON reader through which every case file, study file and `--set` value
/// passes (docs/reliability.md#hostile-input).
struct JsonLimits {
  /// Arrays and objects nested at most this deep (the shipped files need 6; valijson and
  /// nlohmann's dump() recurse once per level).
  static constexpr std::size_t depth = 64;
  /// A file of at most this many bytes (the shipped case and study files are under 4 kB).
  static constexpr std::size_t file_bytes = std::size_t{64} << 20;
};

/// Parses JSON `text` (comments allowed) read from `source` (a file name, or "--set ..."). Throws
/// ConfigError naming the JSON pointer and the line and column for nesting deeper than
/// JsonLimits::depth, a key given twice in one object, and a number beyond the range of a
/// double; "not valid JSON at line L, column C" for a syntax error. `base` is prepended to the
/// pointers (the place a `--set` value goes).
nlohmann::json parse_json_text(const std::string& text, const std::string& source, const std::string& base = "");

/// Like parse_json_text, but returns nothing where `text` is not JSON syntax at all (a `--set`
/// value is then taken as a string); nesting, duplicate keys and overflowing numbers still throw.
std::optional<nlohmann::json> parse_json_value(const std::string& text, const std::string& source,
                                               const std::string& base);

/// Reads and parses `file` (at most JsonLimits::file_bytes); `what` names it in a refusal
/// ("case file", "study file").
nlohmann::json read_json_file(const std::filesystem::path& file, const std::string& what);

/// `text` as a message may show it: control characters and DEL as \u00XX (so a message never
/// ends at an embedded NUL), cut to at most `most` bytes with "..." after.
std::string printable(std::string_view text, std::size_t most = 200);

}  // namespace quicksand
