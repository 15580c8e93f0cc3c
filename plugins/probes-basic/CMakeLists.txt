quicksand_add_plugin(probes_basic
  SOURCES src/coordination_kernel.cpp src/coordination_probe.cpp src/packing_fraction.cpp
          src/particle_trace.cpp src/plate_probe.cpp src/plugin.cpp
          src/contact_gather.cpp src/fabric_kernel.cpp src/fabric_probe.cpp src/stress_kernel.cpp
          src/stress_probe.cpp
  SCHEMAS ${PROJECT_SOURCE_DIR}/schemas/probe/particle_trace.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/probe/coordination.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/probe/packing_fraction.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/probe/plates.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/probe/fabric.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/probe/stress.schema.json)
# probe.stress names plates as probe.shear does (the header-only plate_lookup.hpp).
target_include_directories(quicksand_plugin_probes_basic PRIVATE ${PROJECT_SOURCE_DIR}/plugins/shear-cell/src)
quicksand_set_warnings(quicksand_plugin_probes_basic)
if(QUICKSAND_BUILD_TESTS)
  add_subdirectory(tests)
endif()
