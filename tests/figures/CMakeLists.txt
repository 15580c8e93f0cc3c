# `quicksand figures` on tiny studies: each figure a PNG of the stated size with a side-car listing
# its inputs (tests/figures/figures_test.py). Debian's python3 (python3-matplotlib, python3-numpy,
# installed by scripts/test.sh).
find_program(QUICKSAND_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
# A synthetic study in the probes' formats (failure windows; a missing probe output is one line).
add_test(NAME figures.synthetic_study
         COMMAND ${QUICKSAND_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/figures_test.py" "$<TARGET_FILE:quicksand>"
                 "${CMAKE_CURRENT_BINARY_DIR}/synthetic_work" synthetic)
# A study of a few spheres run by `quicksand study` (about a second), then its figures.
add_test(NAME figures.tiny_study
         COMMAND ${QUICKSAND_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/figures_test.py" "$<TARGET_FILE:quicksand>"
                 "${CMAKE_CURRENT_BINARY_DIR}/tiny_work" real)
set_tests_properties(figures.synthetic_study figures.tiny_study
                     PROPERTIES ENVIRONMENT "QUICKSAND_PYTHON=${QUICKSAND_DEBIAN_PYTHON}")
