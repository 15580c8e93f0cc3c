#include "type_lookup.hpp"

#include <fmt/format.h>

#include "quicksand/config/did_you_mean.hpp"
#include "quicksand/errors.hpp"

namespace quicksand::cli {

const RegisteredType& find_type(const Framework& framework, const std::string& dotted) {
  const auto dot = dotted.find('.');
  const std::string family_name = dotted.substr(0, dot);
  const std::string name = dot == std::string::npos ? "" : dotted.substr(dot + 1);
  std::vector<std::string> families;
  for (Family f : all_families) families.emplace_back(traits(f).schema_folder);
  const auto family = family_from_folder(family_name);
  if (!family) {
    Diagnostic d{"", fmt::format("unknown family \"{}\"", family_name), {}};
    if (auto guess = did_you_mean(family_name, families)) d.details.push_back(fmt::format("did you mean \"{}\"?", *guess));
    std::string list;
    for (const auto& f : families) list += (list.empty() ? "" : ", ") + f;
    d.details.push_back("families: " + list + " (write FAMILY.NAME, e.g. source.lattice)");
    throw ConfigError(dotted, {d});
  }
  if (const auto* t = framework.registry().find(*family, name)) return *t;
  std::vector<std::string> names;
  for (const auto* t : framework.registry().types(*family)) names.push_back(t->name);
  Diagnostic d{"", fmt::format("unknown {} \"{}\"", traits(*family).noun, name), {}};
  if (auto plugin = framework.schemas().providing_plugin(*family, name)) {
    d.details.push_back(fmt::format("provided by plugin \"{}\", which is not loaded", *plugin));
    std::string folders;
    for (const auto& f : framework.searched()) folders += (folders.empty() ? "" : ", ") + f.lexically_normal().string();
    d.details.push_back(folders.empty() ? "no plugin folder was searched" : "searched: " + folders);
  } else if (auto guess = did_you_mean(name, names))
    d.details.push_back(fmt::format("did you mean \"{}\"?", *guess));
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  d.details.push_back("available: " + list);
  throw ConfigError(dotted, {d});
}

}  // namespace quicksand::cli
