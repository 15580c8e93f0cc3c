add_executable(plugin_tests schema_keys_test.cpp)
target_link_libraries(plugin_tests PRIVATE Quicksand::core GTest::gtest_main)
target_compile_definitions(plugin_tests PRIVATE QUICKSAND_PLUGIN_DIR="${QUICKSAND_PLUGIN_OUTPUT_DIR}"
                                           QUICKSAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(plugin_tests quicksand_builtin_plugins)
quicksand_set_warnings(plugin_tests)
gtest_discover_tests(plugin_tests DISCOVERY_MODE PRE_TEST)
