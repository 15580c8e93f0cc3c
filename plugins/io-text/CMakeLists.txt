quicksand_add_plugin(io_text
  SOURCES src/contacts_writer.cpp src/fluid_monitor_writer.cpp src/fluid_profiles_writer.cpp src/lammps_data_writer.cpp
          src/pressure_slice_writer.cpp src/time_series_writer.cpp src/plugin.cpp
  SCHEMAS ${PROJECT_SOURCE_DIR}/schemas/writer/lammps_data.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/writer/time_series.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/writer/fluid_profiles.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/writer/fluid_monitor.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/writer/contacts.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/writer/pressure_slice.schema.json)
quicksand_set_warnings(quicksand_plugin_io_text)
if(QUICKSAND_BUILD_TESTS)
  add_subdirectory(tests)
endif()
