quicksand_add_plugin(fluid_vans
  SOURCES src/plugin.cpp src/vans_incompressible.cpp
  SCHEMAS ${PROJECT_SOURCE_DIR}/schemas/fluid/vans_incompressible.schema.json
  LIBRARIES Eigen3::Eigen)
quicksand_set_warnings(quicksand_plugin_fluid_vans)
