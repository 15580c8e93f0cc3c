# A worked example of a contact law, built against an installed Quicksand (docs/plugins.md).
cmake_minimum_required(VERSION 3.25)
project(quicksand_example_contact VERSION 0.1.0 LANGUAGES CXX)
find_package(Quicksand 0.1 REQUIRED)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
quicksand_add_plugin(example_contact
  SOURCES src/linear_spring.cpp src/plugin.cpp
  SCHEMAS schemas/contact/linear_spring.schema.json)
enable_testing()
quicksand_add_plugin_test(example_contact_tests PLUGIN example_contact SOURCES tests/linear_spring_test.cpp)
