cmake_minimum_required(VERSION 3.25)
project(Quicksand VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Plugin-based coupled CFD-DEM for fluid-saturated granular media")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUICKSAND_NATIVE "Compile for the build machine (-march=native) instead of portable x86-64" OFF)
option(QUICKSAND_BUILD_TESTS "Build the test suite" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(QuicksandBuildTag)
include(QuicksandWarnings)

# The build tree mirrors the install tree (bin/, lib/, lib/quicksand/plugins/, share/quicksand/),
# so the CLI finds its plugins and schemas next to itself in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(QUICKSAND_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/quicksand/plugins")
set(QUICKSAND_SCHEMA_SUBDIR "${CMAKE_INSTALL_DATADIR}/quicksand/schemas")
set(QUICKSAND_PLUGIN_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${QUICKSAND_PLUGIN_SUBDIR}")
set(QUICKSAND_SCHEMA_OUTPUT_DIR "${PROJECT_BINARY_DIR}/${QUICKSAND_SCHEMA_SUBDIR}")
set(QUICKSAND_SCHEMA_INSTALL_DIR "${QUICKSAND_SCHEMA_SUBDIR}")
set(QUICKSAND_PLUGIN_INSTALL_DIR "${QUICKSAND_PLUGIN_SUBDIR}")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem program_options)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
# Shared-memory threads (docs/parallel.md): GCC's libgomp, part of every g++ installation.
find_package(OpenMP REQUIRED COMPONENTS CXX)
# Distributed memory (docs/parallel.md, "Ranks"): OpenMPI through CMake's FindMPI. On by default
# where MPI is installed; without it (or with -DQUICKSAND_MPI=OFF) the build is the serial one,
# which refuses a launch as several processes.
find_package(MPI COMPONENTS CXX QUIET)
option(QUICKSAND_MPI "Build with MPI domain decomposition (needs MPI: libopenmpi-dev)" ${MPI_CXX_FOUND})
if(QUICKSAND_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "QUICKSAND_MPI is ON but no MPI was found: install libopenmpi-dev, or configure with -DQUICKSAND_MPI=OFF")
endif()
message(STATUS "Quicksand: MPI domain decomposition ${QUICKSAND_MPI}")
find_path(VALIJSON_INCLUDE_DIR valijson/validator.hpp REQUIRED)

include(QuicksandAddPlugin)
include(QuicksandPluginTest)
# The CLI that quicksand_add_plugin_test()'s tests run (the installed one out of tree).
set(QUICKSAND_CLI "$<TARGET_FILE:quicksand>")

if(QUICKSAND_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Optional reference data beside the repository (the peer benchmarks' settled beds, not part of
  # it): the regression tests that read them skip when they are absent.
  set(QUICKSAND_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "Optional reference data beside the repository (peers' settled beds)")
endif()

add_subdirectory(core)
add_subdirectory(core/testing)
add_subdirectory(plugins)
add_subdirectory(apps)

# What a run needs and nothing else: the CLI and the plugins it loads by default (no tests);
# scripts/run_example.sh builds only this.
add_custom_target(quicksand_runtime)
add_dependencies(quicksand_runtime quicksand quicksand_builtin_plugins)

if(QUICKSAND_BUILD_TESTS)
  add_subdirectory(core/tests)
  add_subdirectory(tests)
endif()

include(QuicksandPackage)
