# quicksand_set_warnings(TARGET): the warning set of Quicksand's own targets (not exported), and
# -fno-math-errno: nothing reads errno, and without it every std::sqrt keeps a libm call for the
# negative case in the hot loops; -fno-trapping-math: nothing traps on floating-point exceptions,
# and without it the compiler may not turn a select around a division or a square root into
# straight-line code, so the contact loop would not vectorise.
function(quicksand_set_warnings target)
  target_compile_options(${target} PRIVATE -fno-math-errno -fno-trapping-math
    -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wnon-virtual-dtor
    -Woverloaded-virtual -Wdouble-promotion
    # g++ 12 reports false -Wrestrict positives inside libstdc++'s std::string (GCC bug 105329).
    -Wno-restrict)
endfunction()
