# Installs the exported CMake package (find_package(Quicksand)).
include(CMakePackageConfigHelpers)
set(config_dir "${CMAKE_INSTALL_LIBDIR}/cmake/Quicksand")
install(EXPORT QuicksandTargets NAMESPACE Quicksand:: DESTINATION "${config_dir}")
configure_package_config_file(cmake/QuicksandConfig.cmake.in
  "${PROJECT_BINARY_DIR}/QuicksandConfig.cmake" INSTALL_DESTINATION "${config_dir}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/QuicksandConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/QuicksandConfig.cmake"
              "${PROJECT_BINARY_DIR}/QuicksandConfigVersion.cmake"
              cmake/QuicksandAddPlugin.cmake cmake/QuicksandEmbedSchemas.cmake cmake/QuicksandPluginTest.cmake
        DESTINATION "${config_dir}")
install(FILES schemas/case.schema.json schemas/study.schema.json DESTINATION "${QUICKSAND_SCHEMA_SUBDIR}")

# The documentation with its examples and studies (share/doc/quicksand), and the plotting scripts
# beside the figures package (share/quicksand/plot; `quicksand figures` and `quicksand plot` use
# the package installed by apps/quicksand).
install(DIRECTORY docs/ DESTINATION "${CMAKE_INSTALL_DATADIR}/doc/quicksand")
install(FILES apps/plot/plot_study.py apps/plot/failure_summary.py DESTINATION "${CMAKE_INSTALL_DATADIR}/quicksand/plot")
