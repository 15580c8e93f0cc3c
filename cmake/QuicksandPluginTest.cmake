# quicksand_add_plugin_test(NAME SOURCES src... [PLUGIN plugin_name] [LIBRARIES libs...])
# Builds the GoogleTest executable NAME from SOURCES (with gtest_main) against
# Quicksand::plugin_testing (quicksand/testing/plugin_test.hpp) and registers each of its tests
# with CTest as NAME.<Suite>.<Test>. With PLUGIN, the test depends on quicksand_add_plugin(PLUGIN)'s
# library and sees its path as QUICKSAND_TEST_PLUGIN_LIBRARY (LoadedPlugin and run_case() use it),
# and the plugin's source folder is on its include path (tests call the kernels directly:
# #include "src/my_kernel.hpp"). QUICKSAND_TEST_CLI is the quicksand CLI of the Quicksand the
# plugin builds against, QUICKSAND_TEST_SOURCE_DIR the test's source folder. Needs GoogleTest
# (Debian: libgtest-dev) and enable_testing() in the calling project.
function(quicksand_add_plugin_test name)
  cmake_parse_arguments(QPT "" "PLUGIN" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT TARGET GTest::gtest_main)
    find_package(GTest REQUIRED)
  endif()
  include(GoogleTest)
  add_executable(${name} ${QPT_SOURCES})
  target_link_libraries(${name} PRIVATE Quicksand::plugin_testing GTest::gtest_main ${QPT_LIBRARIES})
  target_compile_definitions(${name} PRIVATE QUICKSAND_TEST_CLI="${QUICKSAND_CLI}"
                                             QUICKSAND_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  if(TARGET quicksand)  # inside Quicksand's own tree: the CLI is built with the test
    add_dependencies(${name} quicksand)
  endif()
  if(QPT_PLUGIN)
    set(plugin_target "quicksand_plugin_${QPT_PLUGIN}")
    get_target_property(plugin_dir ${plugin_target} SOURCE_DIR)
    target_include_directories(${name} PRIVATE "${plugin_dir}")
    target_compile_definitions(${name} PRIVATE QUICKSAND_TEST_PLUGIN_LIBRARY="$<TARGET_FILE:${plugin_target}>")
    add_dependencies(${name} ${plugin_target})
  endif()
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_MODE PRE_TEST)
endfunction()
