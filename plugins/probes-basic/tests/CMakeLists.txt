add_executable(probes_basic_tests coordination_kernel_test.cpp fabric_kernel_test.cpp planar_fabric_test.cpp
               stress_kernel_test.cpp ../src/coordination_kernel.cpp ../src/fabric_kernel.cpp ../src/stress_kernel.cpp)
target_include_directories(probes_basic_tests PRIVATE ../src)
target_link_libraries(probes_basic_tests PRIVATE GTest::gtest_main)
quicksand_set_warnings(probes_basic_tests)
gtest_discover_tests(probes_basic_tests DISCOVERY_MODE PRE_TEST)
