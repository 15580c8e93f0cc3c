#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "quicksand/errors.hpp"

namespace quicksand {

/// Validates `instance` against the JSON Schema `schema` with valijson and returns one
/// diagnostic per problem, each at the JSON pointer `base_pointer` + the place in `instance`,
/// naming the value, what is allowed (from the schema) and a did-you-mean where one fits.
std::vector<Diagnostic> check_against_schema(const nlohmann::json& schema,
                                             const nlohmann::json& instance,
                                             const std::string& base_pointer);

/// Fills in every "default" the schema declares for absent properties, recursively through
/// present objects and array items ($refs of `schema` resolved within it).
void fill_defaults(const nlohmann::json& schema, nlohmann::json& instance);

/// Checks every string the schema marks `"x-ref": "materials"` names a key of
/// `root["materials"]`; returns a diagnostic with a did-you-mean for each that does not.
std::vector<Diagnostic> check_references(const nlohmann::json& schema,
                                         const nlohmann::json& instance,
                                         const std::string& base_pointer,
                                         const nlohmann::json& root);

/// Makes every relative string the schema marks `"x-path": true` absolute against `base_dir`
/// (paths in a case are relative to the case file).
void resolve_paths(const nlohmann::json& schema, nlohmann::json& instance, const std::string& base_dir);

/// Describes what a schema allows, for messages: `a number > 0 [s]`, `one of "a", "b"`.
std::string describe_allowed(const nlohmann::json& schema);

}  // namespace quicksand
