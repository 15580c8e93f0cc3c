quicksand_add_plugin(probes_basic
  SOURCES src/coordination_kernel.cpp src/coordination_probe.cpp src/packing_fraction.cpp
          src/particle_trace.cpp src/plate_probe.cpp src/plugin.cpp
  SCHEMAS ${PROJECT_SOURCE_DIR}/schemas/probe/particle_trace.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/probe/coordination.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/probe/packing_fraction.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/probe/plates.schema.json)
quicksand_set_warnings(quicksand_plugin_probes_basic)
if(QUICKSAND_BUILD_TESTS)
  add_subdirectory(tests)
endif()
