# The paper's figures (apps/plot/figures/): python unittest, with Debian's numpy and matplotlib.
find_program(QUICKSAND_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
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
         COMMAND ${QUICKSAND_DEBIAN_PYTHON} -m unittest -v figures_test
         WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(figures.micromechanics_roses_maps_rheology
                     PROPERTIES ENVIRONMENT "${figures_path};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
