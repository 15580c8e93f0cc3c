quicksand_add_plugin(fluid_darcy
  SOURCES src/darcy_compressible.cpp src/plugin.cpp
  SCHEMAS ${PROJECT_SOURCE_DIR}/schemas/fluid/darcy_compressible.schema.json
  LIBRARIES Eigen3::Eigen)
quicksand_set_warnings(quicksand_plugin_fluid_darcy)
