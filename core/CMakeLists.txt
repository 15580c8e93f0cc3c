# The core library: registry, plugin loader, case validation, the coupled loop.
add_library(quicksand_core SHARED
  src/errors.cpp
  src/family.cpp
  src/framework.cpp
  src/parameters.cpp
  src/plugin_loader.cpp
  src/registrar.cpp
  src/registry.cpp
  src/schema_library.cpp
  src/time_function.cpp
  src/version.cpp
  src/config/case_file.cpp
  src/config/case_validator.cpp
  src/config/did_you_mean.cpp
  src/config/json_pointer.cpp
  src/config/json_reader.cpp
  src/config/schema_check.cpp
  src/dem/contact_graph.cpp
  src/dem/neighbour_list.cpp
  src/dem/rigid_plates.cpp
  src/dem/velocity_verlet.cpp
  src/dem/end_of_step_velocity.cpp
  src/fluid/fluid_audit.cpp
  src/fluid/fluid_grid.cpp
  src/fluid/fluid_measures.cpp
  src/fluid/grid_builder.cpp
  src/io/output_files.cpp
  src/loop/case_limits.cpp
  src/loop/case_models.cpp
  src/loop/checkpoint.cpp
  src/loop/checkpoint_checks.cpp
  src/loop/coupled_loop.cpp
  src/loop/coupled_loop_checks.cpp
  src/loop/loop_checkpoints.cpp
  src/loop/loop_ranks.cpp
  src/loop/loop_schedules.cpp
  src/loop/loop_stages.cpp
  src/loop/snapshot_triggers.cpp
  src/loop/domain_reader.cpp
  src/loop/particle_stop_events.cpp
  src/loop/phase_timer.cpp
  src/loop/run_settings.cpp
  src/parallel/communicator.cpp
  src/parallel/decomposition.cpp
  src/parallel/gathered_state.cpp
  src/parallel/threads.cpp
  src/state/material_table.cpp
  src/state/particle_arrays.cpp
  src/state/particle_measures.cpp src/state/layer_measures.cpp src/state/height_bins.cpp)
add_library(Quicksand::core ALIAS quicksand_core)
set_target_properties(quicksand_core PROPERTIES EXPORT_NAME core OUTPUT_NAME quicksand_core
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
quicksand_set_warnings(quicksand_core)

target_include_directories(quicksand_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(quicksand_core SYSTEM PRIVATE ${VALIJSON_INCLUDE_DIR})
# The -march of the build is part of every plugin's build tag: consumers inherit it.
target_compile_definitions(quicksand_core PUBLIC QUICKSAND_MARCH="${QUICKSAND_MARCH}")
target_compile_options(quicksand_core PUBLIC ${QUICKSAND_ARCH_FLAGS})
target_compile_definitions(quicksand_core PRIVATE
  QUICKSAND_VERSION="${PROJECT_VERSION}"
  QUICKSAND_PLUGIN_SUBDIR="${QUICKSAND_PLUGIN_SUBDIR}"
  QUICKSAND_SCHEMA_SUBDIR="${QUICKSAND_SCHEMA_SUBDIR}"
  QUICKSAND_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${QUICKSAND_PLUGIN_SUBDIR}"
  QUICKSAND_INSTALL_SCHEMA_DIR="${CMAKE_INSTALL_PREFIX}/${QUICKSAND_SCHEMA_SUBDIR}")
target_link_libraries(quicksand_core
  PUBLIC nlohmann_json::nlohmann_json fmt::fmt spdlog::spdlog Boost::headers OpenMP::OpenMP_CXX
  PRIVATE Boost::filesystem ${CMAKE_DL_LIBS})

# MPI (docs/parallel.md, "Ranks"): only the core talks to it, and only its .cpp files include mpi.h.
if(QUICKSAND_MPI)
  target_link_libraries(quicksand_core PRIVATE MPI::MPI_CXX)
  target_compile_definitions(quicksand_core PRIVATE QUICKSAND_HAVE_MPI=1)
endif()

quicksand_embed_schemas(quicksand_core quicksand::core_schemas ${PROJECT_SOURCE_DIR}/schemas/case.schema.json)
configure_file(${PROJECT_SOURCE_DIR}/schemas/case.schema.json
               ${QUICKSAND_SCHEMA_OUTPUT_DIR}/case.schema.json COPYONLY)

set(revision_cpp "${CMAKE_CURRENT_BINARY_DIR}/source_revision.cpp")
add_custom_target(quicksand_revision
  COMMAND "${CMAKE_COMMAND}" "-DOUT=${revision_cpp}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
          -P "${PROJECT_SOURCE_DIR}/cmake/QuicksandRevision.cmake"
  BYPRODUCTS "${revision_cpp}" COMMENT "Recording the source revision" VERBATIM)
target_sources(quicksand_core PRIVATE "${revision_cpp}")
add_dependencies(quicksand_core quicksand_revision)

install(TARGETS quicksand_core EXPORT QuicksandTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/quicksand DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
