# Helpers for tests that drive the quicksand CLI: temporary folders, running commands, reading CSV.
add_library(quicksand_test_support STATIC cli_support.cpp)
target_include_directories(quicksand_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quicksand_test_support PUBLIC Quicksand::core)
target_compile_definitions(quicksand_test_support PRIVATE QUICKSAND_CLI="$<TARGET_FILE:quicksand>")
add_dependencies(quicksand_test_support quicksand quicksand_builtin_plugins)
quicksand_set_warnings(quicksand_test_support)
