quicksand_add_plugin(io_vtk
  SOURCES src/base64.cpp src/vtk_writer.cpp src/vtp_format.cpp src/plugin.cpp
  SCHEMAS ${PROJECT_SOURCE_DIR}/schemas/writer/vtk.schema.json)
quicksand_set_warnings(quicksand_plugin_io_vtk)
