#include "quicksand/errors.hpp"

#include <fmt/format.h>

#include "quicksand/config/json_reader.hpp"

namespace quicksand {

namespace {
constexpr auto whole = std::string::npos;

// A detail may hold several lines (a nested error's own "\n  " lines): each is escaped alone.
std::string printable_lines(const std::string& text) {
  std::string out;
  for (std::size_t at = 0;;) {
    const auto end = text.find('\n', at);
    out += printable(std::string_view(text).substr(at, end == std::string::npos ? whole : end - at), whole);
    if (end == std::string::npos) return out;
    out += '\n';
    at = end + 1;
  }
}
}  // namespace

// Every part is shown with its control characters escaped (a detail keeps its line breaks):
// what() is a C string, and a value with an embedded NUL would otherwise end the message there.
std::string format_diagnostics(const std::string& source, const std::vector<Diagnostic>& all) {
  std::string out;
  for (const auto& d : all) {
    out += fmt::format("config error: {} at {}\n  {}\n", printable(source, whole),
                       d.pointer.empty() ? "/" : printable(d.pointer, whole), printable(d.message, whole));
    for (const auto& line : d.details) out += fmt::format("  {}\n", printable_lines(line));
  }
  return out;
}

ConfigError::ConfigError(std::string source, std::vector<Diagnostic> diagnostics)
    : std::runtime_error(format_diagnostics(source, diagnostics)),
      source_(std::move(source)),
      diagnostics_(std::move(diagnostics)) {}

}  // namespace quicksand
