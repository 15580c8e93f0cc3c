// Every built-in type's schema and code agree: each key the schema declares is read by the
// model, the schema's example is valid, and every schema file under schemas/ is registered.
#include <gtest/gtest.h>

#include <filesystem>

#include "quicksand/config/schema_check.hpp"
#include "quicksand/errors.hpp"
#include "quicksand/framework.hpp"

namespace quicksand {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

Framework& built_ins() {
  static Framework fw;
  static bool loaded = false;
  if (!loaded) {
    fw.load_plugins(QUICKSAND_PLUGIN_DIR);
    loaded = true;
  }
  return fw;
}

// Parameters for `type`: its schema's first example (for types with required keys), defaults filled.
json example_parameters(const RegisteredType& type) {
  json params = type.schema.contains("examples") ? type.schema["examples"][0] : json::object();
  fill_defaults(type.schema, params);
  return params;
}

TEST(SchemaKeys, EverySchemaKeyIsReadByItsModel) {
  const auto types = built_ins().registry().all();
  ASSERT_GE(types.size(), 6u);
  for (const auto* type : types) {
    SCOPED_TRACE(std::string(traits(type->family).schema_folder) + "." + type->name);
    const json params = example_parameters(*type);
    EXPECT_TRUE(check_against_schema(type->schema, params, "").empty()) << params.dump();
    Parameters reader(params);
    try {
      EXPECT_NE(type->factory(reader), nullptr);
    } catch (const ParameterError& e) {
      // A reader refuses the example's file, which does not exist here, after reading its keys.
      EXPECT_EQ(e.diagnostic().pointer, "/file") << e.what();
    }
    EXPECT_TRUE(reader.unread().empty()) << "declared but never read: " << reader.unread().front();
  }
}

TEST(SchemaKeys, EverySchemaFileBelongsToARegisteredType) {
  for (Family family : all_families) {
    const fs::path folder = fs::path(QUICKSAND_SOURCE_DIR) / "schemas" / std::string(traits(family).schema_folder);
    if (!fs::is_directory(folder)) continue;
    for (const auto& entry : fs::directory_iterator(folder)) {
      auto name = entry.path().filename().string();
      name = name.substr(0, name.size() - std::string(".schema.json").size());
      EXPECT_NE(built_ins().registry().find(family, name), nullptr) << entry.path();
    }
  }
}

TEST(SchemaKeys, EverySchemaDocumentsEachKeyWithADescription) {
  for (const auto* type : built_ins().registry().all()) {
    EXPECT_TRUE(type->schema.contains("description")) << type->name;
    EXPECT_EQ(type->schema.value("additionalProperties", true), false) << type->name;
    for (const auto& [key, prop] : type->schema["properties"].items())
      EXPECT_TRUE(prop.contains("description")) << type->name << "/" << key;
  }
}

}  // namespace
}  // namespace quicksand
