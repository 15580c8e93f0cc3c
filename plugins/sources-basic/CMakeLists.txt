quicksand_add_plugin(sources_basic
  SOURCES src/csv_spheres.cpp src/lammps_data.cpp src/particle_file.cpp src/lattice.cpp src/particle_list.cpp src/random_spheres.cpp src/plugin.cpp
  SCHEMAS ${PROJECT_SOURCE_DIR}/schemas/source/lattice.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/source/list.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/source/lammps_data.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/source/random_spheres.schema.json
          ${PROJECT_SOURCE_DIR}/schemas/source/csv.schema.json)
quicksand_set_warnings(quicksand_plugin_sources_basic)
