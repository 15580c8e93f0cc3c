# Test support for plugin authors, installed with the package: the header-only target
# Quicksand::plugin_testing (quicksand/testing/plugin_test.hpp, for GoogleTest) and
# quicksand_add_plugin_test() (cmake/QuicksandPluginTest.cmake). docs/plugins.md, "Testing a plugin".
add_library(quicksand_plugin_testing INTERFACE)
add_library(Quicksand::plugin_testing ALIAS quicksand_plugin_testing)
set_target_properties(quicksand_plugin_testing PROPERTIES EXPORT_NAME plugin_testing)
target_include_directories(quicksand_plugin_testing INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(quicksand_plugin_testing INTERFACE quicksand_core)
install(TARGETS quicksand_plugin_testing EXPORT QuicksandTargets)
install(DIRECTORY include/quicksand DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
