# The VTK files read by VTK's own reader (python3-vtk9, installed by scripts/test.sh).
# Debian's python3 (where python3-vtk9 installs), not another one on the PATH.
find_program(QUICKSAND_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME io.vtk_read_by_vtk
         COMMAND ${QUICKSAND_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/vtk_output_test.py" "$<TARGET_FILE:quicksand>"
                 "${CMAKE_CURRENT_BINARY_DIR}/vtk_work")
add_test(NAME io.vtk_fields
         COMMAND ${QUICKSAND_DEBIAN_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/vtk_fields_test.py" "$<TARGET_FILE:quicksand>"
                 "${CMAKE_CURRENT_BINARY_DIR}/vtk_fields_work")
