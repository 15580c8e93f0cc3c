quicksand_add_plugin(probes_basic
  SOURCES src/particle_trace.cpp src/plugin.cpp
  SCHEMAS ${PROJECT_SOURCE_DIR}/schemas/probe/particle_trace.schema.json)
quicksand_set_warnings(quicksand_plugin_probes_basic)
