quicksand_add_plugin(coupling_grid
  SOURCES src/plugin.cpp src/volume_coupling.cpp
  SCHEMAS ${PROJECT_SOURCE_DIR}/schemas/coupling/centroid.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/coupling/smoothed.schema.json)
quicksand_set_warnings(quicksand_plugin_coupling_grid)
if(QUICKSAND_BUILD_TESTS)
  add_subdirectory(tests)
endif()
