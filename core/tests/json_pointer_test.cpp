#include "quicksand/config/json_pointer.hpp"

#include <gtest/gtest.h>

namespace quicksand {
namespace {

using nlohmann::json;

TEST(JsonPointer, AppendEscapesTildeAndSlash) {
  EXPECT_EQ(pointer_append("/a", "b/c~d"), "/a/b~1c~0d");
  EXPECT_EQ(pointer_tokens("/a/b~1c~0d/0"), (std::vector<std::string>{"a", "b/c~d", "0"}));
}

TEST(JsonPointer, SubschemaFollowsPropertiesItemsMapsAndRefs) {
  const json schema = json::parse(R"({
    "definitions": {"m": {"type": "object", "properties": {"rho": {"type": "number"}}}},
    "properties": {
      "list": {"type": "array", "items": {"$ref": "#/definitions/m"}},
      "map": {"type": "object", "additionalProperties": {"$ref": "#/definitions/m"}}
    }})");
  EXPECT_EQ((*subschema_at(schema, "/list/3/rho"))["type"], "number");
  EXPECT_EQ((*subschema_at(schema, "/map/glass/rho"))["type"], "number");
  EXPECT_EQ(subschema_at(schema, "/nothing"), nullptr);
  const json doc = {{"a", {{"b", 2}}}};
  EXPECT_EQ(*value_at(doc, "/a/b"), 2);
  EXPECT_EQ(value_at(doc, "/a/c"), nullptr);
}

}  // namespace
}  // namespace quicksand
