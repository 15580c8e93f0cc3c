#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quicksand/config/case_file.hpp"
#include "quicksand/errors.hpp"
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

/// Every problem of the case's own structure: case.schema.json (run, materials, plugins, the
/// family slots' shape, unknown top-level keys) and its references to /materials; empty when
/// the structure is sound. The models' parameters are not looked at (see resolve_case).
std::vector<Diagnostic> case_structure_problems(const nlohmann::json& doc);

/// Throws ConfigError listing every problem case_structure_problems() finds. `overrides` mark
/// diagnostics they caused.
void check_case_structure(const nlohmann::json& doc, const std::string& source,
                          const std::vector<Override>& overrides = {});

/// Validates the whole case in one pass and returns it resolved: its structure (as
/// case_structure_problems()), each family object's type against the registry (did-you-mean;
/// the providing plugin of a type that is not loaded, with `searched`, the plugin folders
/// searched) and its parameters against that type's schema (every model whose object has a
/// string "type", whatever else is wrong), filling defaults. Throws one ConfigError listing every
/// problem, `earlier` ones (found by the caller, e.g. a missing plugin path) included, ordered by
/// pointer.
ValidatedCase resolve_case(const nlohmann::json& doc, const std::string& source,
                           const Registry& registry, const SchemaLibrary& installed,
                           const std::vector<Override>& overrides = {},
                           std::vector<Diagnostic> earlier = {},
                           const std::vector<std::filesystem::path>& searched = {});

}  // namespace quicksand
