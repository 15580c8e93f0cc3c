# The peers' settled beds read back: packing fraction and coordination as the peers measured them.
add_executable(regression_tests peer_beds_test.cpp)
target_link_libraries(regression_tests PRIVATE quicksand_test_support GTest::gtest_main)
target_compile_definitions(regression_tests PRIVATE QUICKSAND_PEER_DATA="${QUICKSAND_SHARED_DIR}/peers/data")
quicksand_set_warnings(regression_tests)
gtest_discover_tests(regression_tests DISCOVERY_MODE PRE_TEST)
