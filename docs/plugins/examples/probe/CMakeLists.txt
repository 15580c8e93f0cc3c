# A worked example of an analysis probe, built against an installed Quicksand (docs/plugins.md).
cmake_minimum_required(VERSION 3.25)
project(quicksand_example_probe VERSION 0.1.0 LANGUAGES CXX)
find_package(Quicksand 0.1 REQUIRED)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
quicksand_add_plugin(example_probe
  SOURCES src/mean_speed.cpp src/plugin.cpp
  SCHEMAS schemas/probe/mean_speed.schema.json)
enable_testing()
quicksand_add_plugin_test(example_probe_tests PLUGIN example_probe SOURCES tests/mean_speed_test.cpp)
