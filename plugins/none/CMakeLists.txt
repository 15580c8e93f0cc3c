quicksand_add_plugin(none
  SOURCES src/plugin.cpp
  SCHEMAS ${PROJECT_SOURCE_DIR}/schemas/contact/none.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/drag/none.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/fluid/none.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/coupling/none.schema.json)
quicksand_set_warnings(quicksand_plugin_none)
