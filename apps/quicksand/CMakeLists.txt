# The quicksand CLI. It links only the core: every model comes from a plugin loaded at run time.
add_executable(quicksand
  main.cpp
  case_session.cpp
  command_bench.cpp
  command_line.cpp
  command_describe.cpp
  command_plugins.cpp
  command_run.cpp
  command_schema.cpp
  command_study.cpp
  command_validate.cpp
  exit_codes.cpp
  logging.cpp
  output_folder.cpp
  progress.cpp
  run_record.cpp
  schema_table.cpp
  signals.cpp
  type_lookup.cpp
  study/expression.cpp
  study/mohr_coulomb.cpp
  study/study_plan.cpp
  study/study_runner.cpp
  study/study_summary.cpp)
# The study file's schema, embedded (quicksand::cli_schemas::schema("study")) and installed.
quicksand_embed_schemas(quicksand quicksand::cli_schemas ${PROJECT_SOURCE_DIR}/schemas/study.schema.json)
configure_file(${PROJECT_SOURCE_DIR}/schemas/study.schema.json ${QUICKSAND_SCHEMA_OUTPUT_DIR}/study.schema.json COPYONLY)
target_link_libraries(quicksand PRIVATE Quicksand::core Boost::program_options)
quicksand_set_warnings(quicksand)
set_target_properties(quicksand PROPERTIES BUILD_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}"
                                          INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS quicksand RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
