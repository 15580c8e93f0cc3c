#include "quicksand/errors.hpp"

#include <fmt/format.h>

namespace quicksand {

std::string format_diagnostics(const std::string& source, const std::vector<Diagnostic>& all) {
  std::string out;
  for (const auto& d : all) {
    out += fmt::format("config error: {} at {}\n  {}\n", source, d.pointer.empty() ? "/" : d.pointer,
                       d.message);
    for (const auto& line : d.details) out += fmt::format("  {}\n", line);
  }
  return out;
}

ConfigError::ConfigError(std::string source, std::vector<Diagnostic> diagnostics)
    : std::runtime_error(format_diagnostics(source, diagnostics)),
      source_(std::move(source)),
      diagnostics_(std::move(diagnostics)) {}

}  // namespace quicksand
