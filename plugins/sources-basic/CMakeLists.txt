quicksand_add_plugin(sources_basic
  SOURCES src/lattice.cpp src/plugin.cpp
  SCHEMAS ${PROJECT_SOURCE_DIR}/schemas/source/lattice.schema.json)
quicksand_set_warnings(quicksand_plugin_sources_basic)
