quicksand_add_plugin(contact_hertz_mindlin
  SOURCES src/hertz_mindlin.cpp src/linear_spring_dashpot.cpp src/material_pairs.cpp src/restitution.cpp src/plugin.cpp
  SCHEMAS ${PROJECT_SOURCE_DIR}/schemas/contact/hertz_mindlin.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/contact/linear_spring_dashpot.schema.json)
quicksand_set_warnings(quicksand_plugin_contact_hertz_mindlin)
if(QUICKSAND_BUILD_TESTS)
  add_subdirectory(tests)
endif()
