add_executable(cli_tests case_errors_test.cpp checkpoint_errors_test.cpp console_test.cpp hostile_input_test.cpp interruption_test.cpp
                         output_folder_test.cpp particle_file_errors_test.cpp physics_limits_test.cpp plugin_search_test.cpp
                         run_test.cpp study_cases.cpp study_summary_test.cpp study_test.cpp slurm_test.cpp launch_test.cpp)
target_link_libraries(cli_tests PRIVATE quicksand_test_support GTest::gtest_main GTest::gmock)
target_compile_definitions(cli_tests PRIVATE
  QUICKSAND_BUILD_ROOT="${PROJECT_BINARY_DIR}"
  QUICKSAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  QUICKSAND_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/docs/examples")
add_dependencies(cli_tests quicksand quicksand_builtin_plugins)
quicksand_set_warnings(cli_tests)
gtest_discover_tests(cli_tests DISCOVERY_MODE PRE_TEST)

# The study command's stateless parts, compiled from the CLI's sources.
add_executable(study_kernels_test study_kernels_test.cpp ${PROJECT_SOURCE_DIR}/apps/quicksand/study/expression.cpp
               ${PROJECT_SOURCE_DIR}/apps/quicksand/study/mohr_coulomb.cpp
               ${PROJECT_SOURCE_DIR}/apps/quicksand/study/slurm_launcher.cpp
               ${PROJECT_SOURCE_DIR}/apps/quicksand/study/summary_column.cpp
               ${PROJECT_SOURCE_DIR}/apps/quicksand/study/summary_table.cpp)
target_include_directories(study_kernels_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/quicksand)
target_link_libraries(study_kernels_test PRIVATE GTest::gtest_main fmt::fmt nlohmann_json::nlohmann_json)
quicksand_set_warnings(study_kernels_test)
gtest_discover_tests(study_kernels_test DISCOVERY_MODE PRE_TEST)

# The progress display's ETA estimate, compiled from the CLI's source.
add_executable(progress_kernels_test progress_kernels_test.cpp ${PROJECT_SOURCE_DIR}/apps/quicksand/progress.cpp)
target_include_directories(progress_kernels_test PRIVATE ${PROJECT_SOURCE_DIR}/apps/quicksand)
target_link_libraries(progress_kernels_test PRIVATE Quicksand::core GTest::gtest_main)
quicksand_set_warnings(progress_kernels_test)
gtest_discover_tests(progress_kernels_test DISCOVERY_MODE PRE_TEST)
