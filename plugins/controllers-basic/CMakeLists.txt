quicksand_add_plugin(controllers_basic
  SOURCES src/friction_schedule.cpp src/gravity_schedule.cpp src/plugin.cpp
  SCHEMAS ${PROJECT_SOURCE_DIR}/schemas/controller/friction_schedule.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/controller/gravity_schedule.schema.json)
quicksand_set_warnings(quicksand_plugin_controllers_basic)
