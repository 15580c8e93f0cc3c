add_executable(shear_cell_tests shear_kernels_test.cpp failure_windows_test.cpp ../src/failure_windows.cpp)
target_include_directories(shear_cell_tests PRIVATE ../src ${PROJECT_SOURCE_DIR}/core/include)
target_link_libraries(shear_cell_tests PRIVATE GTest::gtest_main)
quicksand_set_warnings(shear_cell_tests)
gtest_discover_tests(shear_cell_tests DISCOVERY_MODE PRE_TEST)

# The layer probes' kernels on hand-built particle states (needs the core's ParticleArrays).
add_executable(layer_profile_tests layer_profile_test.cpp ../src/velocity_fit.cpp
               ../src/layer_profile.cpp)
target_include_directories(layer_profile_tests PRIVATE ../src)
target_link_libraries(layer_profile_tests PRIVATE quicksand_core GTest::gtest_main)
quicksand_set_warnings(layer_profile_tests)
gtest_discover_tests(layer_profile_tests DISCOVERY_MODE PRE_TEST)
