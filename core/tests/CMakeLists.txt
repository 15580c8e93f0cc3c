# Unit tests of the core: registry, loader (with deliberately broken plugins), parameters,
# case validation messages, kernels.
set(test_plugin_dir "${CMAKE_CURRENT_BINARY_DIR}/test_plugins")
function(quicksand_test_plugin name)
  quicksand_add_plugin(${name} NO_INSTALL ${ARGN})
  set_target_properties(quicksand_plugin_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${test_plugin_dir}")
endfunction()
quicksand_test_plugin(test_good SOURCES plugins/good_plugin.cpp
                      SCHEMAS plugins/schemas/probe/test_probe.schema.json)
quicksand_test_plugin(test_duplicate SOURCES plugins/duplicate_plugin.cpp
                      SCHEMAS plugins/duplicate_schemas/probe/test_probe.schema.json
                              plugins/duplicate_schemas/contact/test_unique.schema.json)
quicksand_test_plugin(test_wrong_abi SOURCES plugins/wrong_abi_plugin.cpp)
quicksand_test_plugin(test_wrong_tag SOURCES plugins/wrong_tag_plugin.cpp)
add_library(not_a_plugin MODULE plugins/not_a_plugin.cpp)
set_target_properties(not_a_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${test_plugin_dir}"
                                              OUTPUT_NAME quicksand_not_a_plugin)

add_executable(core_tests
  thread_choice_test.cpp
  did_you_mean_test.cpp
  json_pointer_test.cpp
  loader_test.cpp
  neighbour_list_test.cpp
  decomposition_test.cpp
  parameters_test.cpp
  particle_measures_test.cpp
  rayleigh_time_test.cpp
  schema_check_test.cpp
  time_function_test.cpp
  velocity_verlet_test.cpp)
target_link_libraries(core_tests PRIVATE Quicksand::core GTest::gtest_main)
target_include_directories(core_tests PRIVATE plugins)
target_compile_definitions(core_tests PRIVATE QUICKSAND_TEST_PLUGIN_DIR="${test_plugin_dir}")
add_dependencies(core_tests quicksand_plugin_test_good quicksand_plugin_test_duplicate
                 quicksand_plugin_test_wrong_abi quicksand_plugin_test_wrong_tag not_a_plugin)
quicksand_set_warnings(core_tests)
gtest_discover_tests(core_tests DISCOVERY_MODE PRE_TEST)
