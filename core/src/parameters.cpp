#include "quicksand/parameters.hpp"

#include <fmt/format.h>

#include "quicksand/config/json_pointer.hpp"
#include "quicksand/errors.hpp"

namespace quicksand {

Parameters::Parameters(nlohmann::json values, std::string pointer)
    : Parameters(std::move(values), std::move(pointer), "", std::make_shared<std::set<std::string>>()) {}

Parameters::Parameters(nlohmann::json values, std::string pointer, std::string prefix,
                       std::shared_ptr<std::set<std::string>> read)
    : values_(std::move(values)),
      pointer_(std::move(pointer)),
      prefix_(std::move(prefix)),
      read_(std::move(read)) {}

bool Parameters::has(const std::string& key) const {
  return values_.is_object() && values_.contains(key);
}

const nlohmann::json& Parameters::at(const std::string& key) {
  if (!has(key))
    throw ParameterError(Diagnostic{pointer_append("", key),
                                    fmt::format("missing parameter \"{}\"", key),
                                    {"the model's schema should declare it with a default"}});
  read_->insert(pointer_append(prefix_, key));
  return values_.at(key);
}

double Parameters::number(const std::string& key) { return at(key).get<double>(); }
long long Parameters::integer(const std::string& key) { return at(key).get<long long>(); }
std::string Parameters::string(const std::string& key) { return at(key).get<std::string>(); }
bool Parameters::boolean(const std::string& key) { return at(key).get<bool>(); }
const nlohmann::json& Parameters::raw(const std::string& key) { return at(key); }

std::vector<double> Parameters::numbers(const std::string& key, std::size_t n) {
  auto values = at(key).get<std::vector<double>>();
  if (values.size() != n)
    throw ParameterError(Diagnostic{pointer_append("", key),
                                    fmt::format("expected {} numbers, got {}", n, values.size()),
                                    {}});
  return values;
}

Parameters Parameters::object(const std::string& key) {
  const auto& child = at(key);
  read_->erase(pointer_append(prefix_, key));  // only the leaves the child reads count
  return Parameters(child, pointer_append(pointer_, key), pointer_append(prefix_, key), read_);
}

namespace {
void collect_unread(const nlohmann::json& value, const std::string& path,
                    const std::set<std::string>& read, std::vector<std::string>& out) {
  if (read.count(path)) return;
  if (value.is_object() && !value.empty()) {
    for (const auto& [k, v] : value.items()) collect_unread(v, pointer_append(path, k), read, out);
    return;
  }
  out.push_back(path);
}
}  // namespace

std::vector<std::string> Parameters::unread() const {
  std::vector<std::string> out;
  if (!values_.is_object()) return out;
  for (const auto& [k, v] : values_.items())
    collect_unread(v, pointer_append(prefix_, k), *read_, out);
  return out;
}

}  // namespace quicksand
