#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quicksand/config/case_file.hpp"
#include "quicksand/family.hpp"
#include "quicksand/registry.hpp"
#include "quicksand/schema_library.hpp"

namespace quicksand {

/// One model the case selects, validated, with every default filled in.
struct ModelSelection {
  Family family;
  std::string pointer;     ///< "/contact", "/probes/0", ...
  std::string type;        ///< registered type name
  nlohmann::json common;   ///< family-wide keys ("type", "every")
  nlohmann::json params;   ///< the type's own parameters (its schema's keys)
};

/// A case that passed validation: the resolved document and the models it selects.
struct ValidatedCase {
  nlohmann::json resolved;               ///< the case with every default filled in
  std::vector<ModelSelection> models;    ///< in family order, then list order
};

/// The schema of a whole case (schemas/case.schema.json, embedded in the core).
const nlohmann::json& case_schema();

/// Checks the case against case.schema.json (run, materials, plugins, family slots' shape);
/// throws ConfigError listing every problem. `overrides` mark diagnostics they caused.
void check_case_structure(const nlohmann::json& doc, const std::string& source,
                          const std::vector<Override>& overrides = {});

/// Checks each family object's type against the registry (did-you-mean; the providing plugin
/// of a type that is not loaded) and its parameters against that type's schema, fills defaults,
/// and returns the resolved case; throws ConfigError listing every problem. `searched`, the
/// plugin folders searched, is named when a type's plugin is not loaded.
ValidatedCase resolve_case(const nlohmann::json& doc, const std::string& source,
                           const Registry& registry, const SchemaLibrary& installed,
                           const std::vector<Override>& overrides = {},
                           const std::vector<std::filesystem::path>& searched = {});

}  // namespace quicksand
