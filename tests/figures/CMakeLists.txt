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

set(figures_path "PYTHONPATH=${PROJECT_SOURCE_DIR}/apps/plot")
# The mu(I_v) binning and fit: synthetic samples give back their curve, bins under 5 samples
# are dropped, drained + undrained counts add up, an exact curve has R^2 = 1.
add_test(NAME figures.rheology_fit
         COMMAND ${QUICKSAND_DEBIAN_PYTHON} -m unittest -v rheology_fit_test
         WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(figures.rheology_fit PROPERTIES ENVIRONMENT "${figures_path};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
# Figures 4, 5, 7 and 10 from a tiny synthetic study (fixture.py, seconds): each PNG of its stated
# size with a side-car listing its inputs; failure snapshots or the slip-onset fallback; a
# missing input names its probe.
add_test(NAME figures.micromechanics_roses_maps_rheology
         COMMAND ${QUICKSAND_DEBIAN_PYTHON} -m unittest -v micromechanics_figures_test
         WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(figures.micromechanics_roses_maps_rheology
                     PROPERTIES ENVIRONMENT "${figures_path};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
