# The peers' settled beds read back: packing fraction and coordination as the peers measured them.
# The beds are optional reference data beside the repository (QUICKSAND_SHARED_DIR/peers/data,
# README "Optional peer data"); without them these tests are not registered, and configure says so
# once, rather than the test run listing them as skipped.
set(peer_data "${QUICKSAND_SHARED_DIR}/peers/data")
if(NOT EXISTS "${peer_data}/settled_10k_mu0.5.data.gz")
  message(STATUS "Peer-bed regression tests not registered: no peer data in ${peer_data} (optional)")
  return()
endif()
add_executable(regression_tests peer_beds_test.cpp)
target_link_libraries(regression_tests PRIVATE quicksand_test_support GTest::gtest_main)
target_compile_definitions(regression_tests PRIVATE QUICKSAND_PEER_DATA="${peer_data}")
quicksand_set_warnings(regression_tests)
gtest_discover_tests(regression_tests DISCOVERY_MODE PRE_TEST)
