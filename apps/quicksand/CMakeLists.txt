# The quicksand CLI. It links only the core: every model comes from a plugin loaded at run time.
add_executable(quicksand
  main.cpp
  case_session.cpp
  command_bench.cpp
  command_line.cpp
  command_describe.cpp
  command_figures.cpp
  command_plugins.cpp
  command_run.cpp
  command_schema.cpp
  command_study.cpp
  command_validate.cpp
  editor_schema.cpp
  exit_codes.cpp
  launch_check.cpp
  logging.cpp
  output_folder.cpp
  console.cpp
  progress.cpp
  run_record.cpp
  schema_table.cpp
  signals.cpp
  stage_start.cpp
  type_lookup.cpp
  study/case_state.cpp
  study/expression.cpp
  study/mohr_coulomb.cpp
  study/slurm_cases.cpp
  study/slurm_launcher.cpp
  study/study_log.cpp
  study/study_plan.cpp
  study/study_runner.cpp
  study/study_summary.cpp
  study/summary_column.cpp
  study/summary_table.cpp)
# The study file's schema, embedded (quicksand::cli_schemas::schema("study")) and installed.
quicksand_embed_schemas(quicksand quicksand::cli_schemas ${PROJECT_SOURCE_DIR}/schemas/study.schema.json)
configure_file(${PROJECT_SOURCE_DIR}/schemas/study.schema.json ${QUICKSAND_SCHEMA_OUTPUT_DIR}/study.schema.json COPYONLY)
target_link_libraries(quicksand PRIVATE Quicksand::core Boost::program_options)
quicksand_set_warnings(quicksand)
set_target_properties(quicksand PROPERTIES BUILD_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}"
                                          INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS quicksand RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The figures package (Python): installed under share/quicksand/figures; `quicksand figures` finds it
# there beside the executable, in this source tree (a build tree), or at the install prefix.
set(QUICKSAND_FIGURES_SUBDIR "${CMAKE_INSTALL_DATADIR}/quicksand/figures")
target_compile_definitions(quicksand PRIVATE
  QUICKSAND_FIGURES_SUBDIR="${QUICKSAND_FIGURES_SUBDIR}"
  QUICKSAND_INSTALL_FIGURES_DIR="${CMAKE_INSTALL_PREFIX}/${QUICKSAND_FIGURES_SUBDIR}"
  QUICKSAND_SOURCE_FIGURES_DIR="${PROJECT_SOURCE_DIR}/apps/plot/figures")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/apps/plot/figures/ DESTINATION ${QUICKSAND_FIGURES_SUBDIR}
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
