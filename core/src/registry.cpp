#include "quicksand/registry.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "quicksand/errors.hpp"

namespace quicksand {

namespace {
[[noreturn]] void throw_duplicate(const RegisteredType& first, const RegisteredType& second) {
  throw PluginError(fmt::format(
      "{} \"{}\" is registered twice: by plugin \"{}\" ({}) and by plugin \"{}\" ({})\n"
      "  remove one of the two libraries from the plugin search path, or rename the type",
      traits(first.family).noun, first.name, first.plugin->name, first.plugin->library_path,
      second.plugin->name, second.plugin->library_path));
}
}  // namespace

const RegisteredType* Registry::clash(const RegisteredType& type) const {
  return find(type.family, type.name);
}

void Registry::add_all(std::vector<RegisteredType> types) {
  for (std::size_t i = 0; i < types.size(); ++i) {
    if (const auto* old = clash(types[i])) throw_duplicate(*old, types[i]);
    for (std::size_t j = 0; j < i; ++j)
      if (types[j].family == types[i].family && types[j].name == types[i].name)
        throw_duplicate(types[j], types[i]);
  }
  for (auto& type : types) {
    std::string name = type.name;
    types_[type.family].emplace(std::move(name), std::move(type));
  }
}

const RegisteredType* Registry::find(Family family, const std::string& name) const {
  auto f = types_.find(family);
  if (f == types_.end()) return nullptr;
  auto it = f->second.find(name);
  return it == f->second.end() ? nullptr : &it->second;
}

std::vector<const RegisteredType*> Registry::types(Family family) const {
  std::vector<const RegisteredType*> out;
  if (auto f = types_.find(family); f != types_.end())
    for (const auto& [name, type] : f->second) out.push_back(&type);
  return out;
}

std::vector<const RegisteredType*> Registry::all() const {
  std::vector<const RegisteredType*> out;
  for (Family family : all_families)
    for (const auto* type : types(family)) out.push_back(type);
  return out;
}

std::shared_ptr<Pluggable> Registry::create_erased(Family family, const std::string& name,
                                                   Parameters& params) const {
  const RegisteredType* type = find(family, name);
  if (!type)
    throw std::out_of_range(fmt::format("no {} named \"{}\" is registered", traits(family).noun, name));
  std::unique_ptr<Pluggable> made = type->factory(params);
  // The deleter holds the library: the model's code stays mapped until the model is gone.
  return std::shared_ptr<Pluggable>(made.release(),
                                    [library = type->library](Pluggable* p) { delete p; });
}

}  // namespace quicksand
