# Closed-form checks of the contact mechanics, each case run through the quicksand CLI.
add_executable(analytic_tests contact_impact_test.cpp contact_motion_test.cpp plates_test.cpp checkpoint_test.cpp packing_test.cpp
               fluid_test.cpp fluid_outputs_test.cpp vans_test.cpp vans_bounds_test.cpp shear_cell_test.cpp
               contact_cases_test.cpp output_timing_test.cpp contact_output_test.cpp layer_probes_test.cpp failure_test.cpp staged_reproduction_test.cpp
               threads_test.cpp ranks_test.cpp
               analytic_cases.cpp)
target_link_libraries(analytic_tests PRIVATE quicksand_test_support GTest::gtest_main)
quicksand_set_warnings(analytic_tests)
gtest_discover_tests(analytic_tests DISCOVERY_MODE PRE_TEST)

# probe.fabric and probe.stress through the CLI (issue 17).
add_executable(micromechanics_tests micromechanics_test.cpp micromechanics_box_test.cpp analytic_cases.cpp)
target_link_libraries(micromechanics_tests PRIVATE quicksand_test_support GTest::gtest_main)
quicksand_set_warnings(micromechanics_tests)
gtest_discover_tests(micromechanics_tests DISCOVERY_MODE PRE_TEST)
