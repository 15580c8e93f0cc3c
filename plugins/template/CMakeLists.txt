# A third-party plugin: builds in Quicksand's tree or, alone, against an installed Quicksand.
cmake_minimum_required(VERSION 3.25)
project(quicksand_template_plugin VERSION 0.1.0 LANGUAGES CXX)
if(NOT TARGET Quicksand::core)
  find_package(Quicksand 0.1 REQUIRED)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  option(QUICKSAND_BUILD_TESTS "Build the plugin's tests (GoogleTest: libgtest-dev)" ON)
endif()
quicksand_add_plugin(template
  SOURCES src/template_energy.cpp src/plugin.cpp
  SCHEMAS schemas/probe/template_energy.schema.json)

# The plugin's own tests, with Quicksand's test support (docs/plugins.md, "Testing a plugin").
if(QUICKSAND_BUILD_TESTS)
  enable_testing()
  quicksand_add_plugin_test(template_tests PLUGIN template
    SOURCES tests/template_energy_test.cpp src/template_energy.cpp)
endif()
