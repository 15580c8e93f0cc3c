# A worked example of a boundary controller, built against an installed Quicksand (docs/plugins.md).
cmake_minimum_required(VERSION 3.25)
project(quicksand_example_controller VERSION 0.1.0 LANGUAGES CXX)
find_package(Quicksand 0.1 REQUIRED)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
quicksand_add_plugin(example_controller
  SOURCES src/plate_force_ramp.cpp src/plugin.cpp
  SCHEMAS schemas/controller/plate_force_ramp.schema.json)
enable_testing()
quicksand_add_plugin_test(example_controller_tests PLUGIN example_controller SOURCES tests/plate_force_ramp_test.cpp)
