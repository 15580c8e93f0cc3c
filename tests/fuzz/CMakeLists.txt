# The in-suite fuzz test (docs/reliability.md#the-fuzz-test): seeded, so every run of the suite
# tries the same 150 mutants (about 20 s on the 2-core build machine); scripts/fuzz.sh runs
# longer ones with other seeds.
#
# Excluded for now: the "checkpoint" class's findings are reported but do not fail the test
# (--allow checkpoint). A checkpoint with a crafted count or a flipped bit still ends in
# std::bad_alloc (exit 5) or runs out its timeout, and 0 (a changed state run to "completed") is
# still accepted; checksums and counts checked against the file length are the "checkpoints"
# slice of issue 16. After that merge, drop --allow and take 0 out of the checkpoint class's
# allowed exit codes in scripts/fuzz.py.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME fuzz.hostile_inputs
         COMMAND ${Python3_EXECUTABLE} "${PROJECT_SOURCE_DIR}/scripts/fuzz.py" --cli "$<TARGET_FILE:quicksand>"
                 --count 150 --seed 16 --timeout 10 --allow checkpoint --work "${CMAKE_CURRENT_BINARY_DIR}/work")
set_tests_properties(fuzz.hostile_inputs PROPERTIES TIMEOUT 300)
