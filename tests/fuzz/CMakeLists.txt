# The in-suite fuzz test (docs/reliability.md#the-fuzz-test): seeded, so every run of the suite
# tries the same 150 mutants (about 20 s on the 2-core build machine); scripts/fuzz.sh runs
# longer ones with other seeds.
#
# Every class fails the test on a finding (a signal death, a timeout, an exit code outside its
# class's set, a refusal without a place or that wrote its output folder, a NUL in a message).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME fuzz.hostile_inputs
         COMMAND ${Python3_EXECUTABLE} "${PROJECT_SOURCE_DIR}/scripts/fuzz.py" --cli "$<TARGET_FILE:quicksand>"
                 --count 150 --seed 16 --timeout 10 --work "${CMAKE_CURRENT_BINARY_DIR}/work")
set_tests_properties(fuzz.hostile_inputs PROPERTIES TIMEOUT 300)
