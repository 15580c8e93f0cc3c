# `quicksand figures` on a tiny synthetic study (tiny_study.py): each figure a PNG of the stated
# size with a side-car listing its inputs; a missing probe output one line, no traceback.
# Debian's python3 (python3-matplotlib and python3-numpy, installed by scripts/test.sh).
find_program(QUICKSAND_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME figures.tiny_study
         COMMAND ${QUICKSAND_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/figures_test.py" "$<TARGET_FILE:quicksand>"
                 "${CMAKE_CURRENT_BINARY_DIR}/figures_work")
set_tests_properties(figures.tiny_study PROPERTIES ENVIRONMENT "QUICKSAND_PYTHON=${QUICKSAND_DEBIAN_PYTHON}")
