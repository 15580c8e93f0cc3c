quicksand_add_plugin(shear_cell
  SOURCES src/plugin.cpp src/servo_normal_stress.cpp src/shear_probe.cpp src/shear_velocity.cpp src/failure_windows.cpp
          src/velocity_fit.cpp src/layer_profile.cpp
          src/layer_profiles_probe.cpp src/rheology_probe.cpp
  SCHEMAS ${PROJECT_SOURCE_DIR}/schemas/controller/servo_normal_stress.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/controller/shear_velocity.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/controller/shear_stress.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/controller/pore_pressure.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/probe/shear.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/probe/layer_profiles.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/probe/rheology.schema.json)
quicksand_set_warnings(quicksand_plugin_shear_cell)
if(QUICKSAND_BUILD_TESTS)
  add_subdirectory(tests)
endif()
