# A worked example of a drag law, built against an installed Quicksand (docs/plugins.md).
cmake_minimum_required(VERSION 3.25)
project(quicksand_example_drag VERSION 0.1.0 LANGUAGES CXX)
find_package(Quicksand 0.1 REQUIRED)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
quicksand_add_plugin(example_drag
  SOURCES src/stokes_cunningham.cpp src/plugin.cpp
  SCHEMAS schemas/drag/stokes_cunningham.schema.json)
enable_testing()
quicksand_add_plugin_test(example_drag_tests PLUGIN example_drag SOURCES tests/stokes_cunningham_test.cpp)
