#pragma once
#include <nlohmann/json.hpp>

#include "quicksand/registry.hpp"

namespace quicksand::cli {

/// The case schema for editors (VS Code's JSON language server and other draft-07 tools):
/// case.schema.json with each family slot (contact, drag, ..., sources[]) made a choice on its
/// "type": `"type"` is one of the registered names, and an `allOf` of
/// `if {"properties": {"type": {"const": NAME}}} then {"$ref": "#/definitions/FAMILY.NAME"}`
/// applies that type's schema (its parameters beside the family-wide keys) to the object. The
/// per-type schemas are under "definitions", their own "$ref"s rewritten to stay inside them.
nlohmann::json editor_case_schema(const Registry& registry);

}  // namespace quicksand::cli
