#pragma once
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "quicksand/registry.hpp"

namespace quicksand {

/// What a plugin declares about one of its types.
struct TypeSpec {
  std::string name;                    ///< user-facing name, unique within the family
  std::string summary;                 ///< one line
  std::string_view schema;             ///< JSON Schema text (embedded at build time)
  std::vector<std::string> citations;  ///< literature the closure comes from
};

/// Handed to a plugin's register_into(): the only way a plugin adds types to a framework.
/// Types are staged and reach the registry only when the whole plugin registered cleanly.
class Registrar {
 public:
  /// Adds to `registry` on behalf of `plugin`, whose loaded library `library` keeps alive.
  Registrar(std::shared_ptr<const PluginInfo> plugin, std::shared_ptr<const void> library);

  /// Registers `Model` (derived from interface `I`), built as `Model(Parameters&)`.
  template <class I, class Model>
  void add(TypeSpec spec) {
    static_assert(std::is_base_of_v<I, Model>, "Model must implement interface I");
    add_erased(I::family, std::move(spec),
               [](Parameters& p) -> std::unique_ptr<Pluggable> { return std::make_unique<Model>(p); });
  }

  /// The types added so far (for the loader to commit).
  std::vector<RegisteredType> take() { return std::move(staged_); }

 private:
  void add_erased(Family family, TypeSpec spec, Factory factory);
  std::vector<RegisteredType> staged_;
  std::shared_ptr<const PluginInfo> plugin_;
  std::shared_ptr<const void> library_;
};

}  // namespace quicksand
