quicksand_add_plugin(drag_laws
  SOURCES src/beetstra.cpp src/di_felice.cpp src/gidaspow.cpp src/koch_hill.cpp
          src/schiller_naumann.cpp src/syamlal_obrien.cpp src/wen_yu.cpp src/plugin.cpp
  SCHEMAS ${PROJECT_SOURCE_DIR}/schemas/drag/beetstra.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/drag/di_felice.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/drag/gidaspow.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/drag/koch_hill.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/drag/schiller_naumann.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/drag/syamlal_obrien.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/drag/wen_yu.schema.json)
quicksand_set_warnings(quicksand_plugin_drag_laws)
if(QUICKSAND_BUILD_TESTS)
  add_subdirectory(tests)
endif()
