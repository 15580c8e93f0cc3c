# Kernel and class tests of the drag laws against docs/theory.md §4-5 (the classes are compiled in).
add_executable(drag_laws_tests
  dense_laws_test.cpp drag_law_classes_test.cpp single_sphere_test.cpp syamlal_obrien_test.cpp
  ../src/beetstra.cpp ../src/di_felice.cpp ../src/gidaspow.cpp ../src/koch_hill.cpp
  ../src/schiller_naumann.cpp ../src/syamlal_obrien.cpp ../src/wen_yu.cpp)
target_include_directories(drag_laws_tests PRIVATE ../src)
target_link_libraries(drag_laws_tests PRIVATE Quicksand::core GTest::gtest_main)
target_compile_definitions(drag_laws_tests PRIVATE QUICKSAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
quicksand_set_warnings(drag_laws_tests)
gtest_discover_tests(drag_laws_tests DISCOVERY_MODE PRE_TEST)
