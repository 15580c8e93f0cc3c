#include "quicksand/errors.hpp"

#include <fmt/format.h>

#include "quicksand/config/json_reader.hpp"

namespace quicksand {

// Every part is shown with its control characters escaped: what() is a C string, and a value
// with an embedded NUL would otherwise end the message there.
std::string format_diagnostics(const std::string& source, const std::vector<Diagnostic>& all) {
  constexpr auto whole = std::string::npos;
  std::string out;
  for (const auto& d : all) {
    out += fmt::format("config error: {} at {}\n  {}\n", printable(source, whole),
                       d.pointer.empty() ? "/" : printable(d.pointer, whole), printable(d.message, whole));
    for (const auto& line : d.details) out += fmt::format("  {}\n", printable(line, whole));
  }
  return out;
}

ConfigError::ConfigError(std::string source, std::vector<Diagnostic> diagnostics)
    : std::runtime_error(format_diagnostics(source, diagnostics)),
      source_(std::move(source)),
      diagnostics_(std::move(diagnostics)) {}

}  // namespace quicksand
