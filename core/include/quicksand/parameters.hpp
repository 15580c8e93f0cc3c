#pragma once
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace quicksand {

/// Read access to one model's validated parameters (defaults already filled in). Records which
/// keys the model read, so that tests can find schema keys that no code reads.
class Parameters {
 public:
  /// Wraps the parameter object `values`; `pointer` is where it sits in the case (for messages).
  explicit Parameters(nlohmann::json values, std::string pointer = "");

  /// True when `key` is present (given or defaulted).
  bool has(const std::string& key) const;
  /// A number, in the units of the schema's `x-units`.
  double number(const std::string& key);
  /// An integer.
  long long integer(const std::string& key);
  /// A string.
  std::string string(const std::string& key);
  /// A boolean.
  bool boolean(const std::string& key);
  /// A fixed-length array of numbers (vectors, boxes), checked for length `n`.
  std::vector<double> numbers(const std::string& key, std::size_t n);
  /// A nested object, read through its own reader that records into this one.
  Parameters object(const std::string& key);
  /// The raw JSON of `key` (counts the whole subtree as read).
  const nlohmann::json& raw(const std::string& key);

  /// Where these parameters sit in the case, as a JSON pointer.
  const std::string& pointer() const { return pointer_; }
  /// JSON pointers, relative to this reader, of every leaf of `values` nobody read.
  std::vector<std::string> unread() const;

 private:
  Parameters(nlohmann::json values, std::string pointer, std::string prefix,
             std::shared_ptr<std::set<std::string>> read);
  const nlohmann::json& at(const std::string& key);

  nlohmann::json values_;
  std::string pointer_;
  std::string prefix_;
  std::shared_ptr<std::set<std::string>> read_;
};

}  // namespace quicksand
