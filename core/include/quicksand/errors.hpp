#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace quicksand {

/// One problem found in a case: where (a JSON pointer), what (one line), and details (the value,
/// what is allowed, a did-you-mean, which plugin provides a missing name).
struct Diagnostic {
  std::string pointer;               ///< JSON pointer into the case, "" for the whole document
  std::string message;               ///< one line saying what is wrong
  std::vector<std::string> details;  ///< indented lines under the message
};

/// A case was refused before anything ran. `what()` is the formatted report.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string source, std::vector<Diagnostic> diagnostics);
  /// The file (or "--set ...") the case came from.
  const std::string& source() const { return source_; }
  /// Every problem found, in document order.
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::string source_;
  std::vector<Diagnostic> diagnostics_;
};

/// Formats diagnostics the way users see them: "config error: FILE at POINTER" + details.
std::string format_diagnostics(const std::string& source, const std::vector<Diagnostic>& all);

/// A model refused its parameters (a value the schema allows but the model cannot use).
/// The case resolver turns it into a ConfigError at the model's place in the case.
class ParameterError : public std::runtime_error {
 public:
  ParameterError(Diagnostic diagnostic)
      : std::runtime_error(diagnostic.message), diagnostic_(std::move(diagnostic)) {}
  /// What is wrong, with `pointer` relative to the model's object ("/region/0").
  const Diagnostic& diagnostic() const { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

/// A plugin could not be loaded or registered: bad file, ABI or build-tag mismatch, duplicate.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A run stopped because the state became unphysical (NaN, runaway overlap).
class RunDiverged : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace quicksand
