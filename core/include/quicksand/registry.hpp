#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quicksand/family.hpp"
#include "quicksand/interfaces/pluggable.hpp"
#include "quicksand/parameters.hpp"

namespace quicksand {

/// Identity of a loaded plugin library.
struct PluginInfo {
  std::string name;          ///< from the descriptor
  std::string version;       ///< from the descriptor
  std::string library_path;  ///< canonical path of the shared library
  std::string build_tag;     ///< from the descriptor (equal to the core's)
};

/// Builds a model from its validated parameters.
using Factory = std::function<std::unique_ptr<Pluggable>(Parameters&)>;

/// One registered type: a name within a family, its schema, and how to build it.
struct RegisteredType {
  std::shared_ptr<const void> library;  ///< keeps the shared library loaded; destroyed last
  Family family;
  std::string name;                    ///< user-facing, lower_snake_case
  std::string summary;                 ///< one line for `quicksand plugins`
  nlohmann::json schema;               ///< its JSON Schema (the single source of its parameters)
  std::vector<std::string> citations;  ///< literature the closure comes from
  std::shared_ptr<const PluginInfo> plugin;
  Factory factory;
};

/// The types known to one framework instance. Not global: two instances are independent.
class Registry {
 public:
  /// Adds all of `types` or none: throws PluginError naming both plugins when a name is taken
  /// in its family (already, or twice within `types`).
  void add_all(std::vector<RegisteredType> types);
  /// The type called `name` in `family`, or nullptr.
  const RegisteredType* find(Family family, const std::string& name) const;
  /// Every type of `family`, sorted by name.
  std::vector<const RegisteredType*> types(Family family) const;
  /// Every type, by family then name.
  std::vector<const RegisteredType*> all() const;

  /// Builds a model of interface `I` (whose family must match) from `params`; throws
  /// std::out_of_range for an unknown name. The model keeps the library that made it loaded.
  template <class I>
  std::shared_ptr<I> create(const std::string& name, Parameters& params) const {
    return std::static_pointer_cast<I>(create_erased(I::family, name, params));
  }

 private:
  const RegisteredType* clash(const RegisteredType& type) const;
  std::shared_ptr<Pluggable> create_erased(Family family, const std::string& name,
                                           Parameters& params) const;
  std::map<Family, std::map<std::string, RegisteredType>> types_;
};

}  // namespace quicksand
