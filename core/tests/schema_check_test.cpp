// Messages of the schema checker: each kind of bad value names the place, the value, what is
// allowed (with units) and a did-you-mean where one fits.
#include "quicksand/config/schema_check.hpp"

#include <gmock/gmock.h>
#include <algorithm>
#include <gtest/gtest.h>

namespace quicksand {
namespace {

using nlohmann::json;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const json schema = json::parse(R"({
  "type": "object", "additionalProperties": false, "required": ["duration"],
  "properties": {
    "duration": {"type": "number", "exclusiveMinimum": 0, "x-units": "s"},
    "mode": {"type": "string", "enum": ["auto", "bar", "log"], "default": "auto"},
    "inner": {"type": "object", "additionalProperties": false, "default": {},
              "properties": {"dem": {"type": "number", "minimum": 0, "maximum": 1, "default": 0.2},
                             "fluid": {"type": "number"}}},
    "g": {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3, "x-units": "m/s^2"},
    "material": {"type": "string", "x-ref": "materials"}
  }})");

Diagnostic only(const json& instance) {
  auto all = check_against_schema(schema, instance, "/base");
  EXPECT_EQ(all.size(), 1u) << instance.dump();
  return all.empty() ? Diagnostic{} : all[0];
}

TEST(SchemaCheck, UnknownKeyWithDidYouMean) {
  auto d = only({{"duration", 1}, {"inner", {{"dme", 0.1}}}});
  EXPECT_EQ(d.pointer, "/base/inner/dme");
  EXPECT_EQ(d.message, "unknown key \"dme\"");
  EXPECT_THAT(d.details, ElementsAre("did you mean \"dem\"?", "allowed keys: dem, fluid"));
}

TEST(SchemaCheck, WrongType) {
  auto d = only({{"duration", "long"}});
  EXPECT_EQ(d.pointer, "/base/duration");
  EXPECT_EQ(d.message, "wrong type: got string \"long\"");
  EXPECT_THAT(d.details, ElementsAre("allowed: a number > 0 [s]"));
}

TEST(SchemaCheck, OutOfRange) {
  auto d = only({{"duration", 1}, {"inner", {{"dem", 1.5}}}});
  EXPECT_EQ(d.pointer, "/base/inner/dem");
  EXPECT_EQ(d.message, "value 1.5 is out of range");
  EXPECT_THAT(d.details, ElementsAre("allowed: a number >= 0 and <= 1"));
}

TEST(SchemaCheck, BadEnumWithDidYouMean) {
  auto d = only({{"duration", 1}, {"mode", "lgo"}});
  EXPECT_EQ(d.message, "value \"lgo\" is not one of the allowed values");
  EXPECT_THAT(d.details, ElementsAre("allowed: one of \"auto\", \"bar\", \"log\"", "did you mean \"log\"?"));
}

TEST(SchemaCheck, MissingRequiredKey) {
  auto d = only(json::object());
  EXPECT_EQ(d.pointer, "/base/duration");
  EXPECT_EQ(d.message, "missing required key \"duration\"");
  EXPECT_THAT(d.details, ElementsAre("allowed: a number > 0 [s]"));
}

TEST(SchemaCheck, WrongArrayLength) {
  auto d = only({{"duration", 1}, {"g", {0, -9.81}}});
  EXPECT_EQ(d.pointer, "/base/g");
  EXPECT_EQ(d.message, "wrong number of items: got 2");
  EXPECT_THAT(d.details, ElementsAre("allowed: an array of 3 numbers [m/s^2]"));
}

TEST(SchemaCheck, ReportsEveryProblemOnce) {
  auto all = check_against_schema(schema, {{"duration", -1}, {"mode", "x"}, {"inner", {{"dem", -1}}}}, "");
  ASSERT_EQ(all.size(), 3u);
}

TEST(SchemaCheck, AnUnknownKeyIsKeptBesideADeeperError) {
  // valijson also reports the deeper error at the root as "failed to validate"; that report is
  // dropped, the root's unknown key is not.
  auto all = check_against_schema(schema, {{"duration", 1}, {"colour", 1}, {"inner", {{"dem", 7}}}}, "");
  ASSERT_EQ(all.size(), 2u);
  const auto colour = std::find_if(all.begin(), all.end(), [](const Diagnostic& d) { return d.pointer == "/colour"; });
  ASSERT_NE(colour, all.end());
  EXPECT_EQ(colour->message, "unknown key \"colour\"");
  EXPECT_TRUE(std::any_of(all.begin(), all.end(), [](const Diagnostic& d) { return d.pointer == "/inner/dem"; }));
}

TEST(SchemaCheck, EveryUnknownKeyOfAnObject) {
  // valijson names only the first unknown key of an object.
  auto all = check_against_schema(schema, {{"duration", 1}, {"inner", {{"dme", 0.1}, {"fluidd", 1}, {"x", 2}}}}, "");
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(all[0].pointer, "/inner/dme");
  EXPECT_EQ(all[1].pointer, "/inner/fluidd");
  EXPECT_THAT(all[1].details, ElementsAre("did you mean \"fluid\"?", "allowed keys: dem, fluid"));
  EXPECT_EQ(all[2].pointer, "/inner/x");
  EXPECT_THAT(all[2].details, ElementsAre("allowed keys: dem, fluid"));
}

TEST(SchemaCheck, FillsDefaultsRecursively) {
  json instance = {{"duration", 1}};
  fill_defaults(schema, instance);
  EXPECT_EQ(instance["mode"], "auto");
  EXPECT_EQ(instance["inner"]["dem"], 0.2);
  EXPECT_FALSE(instance["inner"].contains("fluid"));
}

TEST(SchemaCheck, ReferencesMustNameAMaterial) {
  const json root = {{"materials", {{"glass", json::object()}, {"steel", json::object()}}}};
  auto found = check_references(schema, {{"material", "glas"}}, "/sources/0", root);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].pointer, "/sources/0/material");
  EXPECT_EQ(found[0].message, "\"glas\" is not in /materials");
  EXPECT_THAT(found[0].details, ElementsAre("did you mean \"glass\"?", "defined in /materials: glass, steel"));
  EXPECT_TRUE(check_references(schema, {{"material", "steel"}}, "", root).empty());
}

}  // namespace
}  // namespace quicksand
