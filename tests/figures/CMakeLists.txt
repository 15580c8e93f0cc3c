# The paper's figures (apps/plot/figures/): python unittest, with Debian's numpy and matplotlib.
find_program(QUICKSAND_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
set(figures_path "PYTHONPATH=${PROJECT_SOURCE_DIR}/apps/plot")
# The mu(I_v) binning and fit: synthetic samples give back their curve, bins under 5 samples
# are dropped, drained + undrained counts add up, an exact curve has R^2 = 1.
add_test(NAME figures.rheology_fit
         COMMAND ${QUICKSAND_DEBIAN_PYTHON} -m unittest -v rheology_fit_test
         WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
set_tests_properties(figures.rheology_fit PROPERTIES ENVIRONMENT "${figures_path};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
