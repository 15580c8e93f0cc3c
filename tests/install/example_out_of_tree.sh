#!/usr/bin/env bash
# Builds one worked example plugin (docs/plugins/examples/NAME) out of tree against the
# installed package in PREFIX (find_package(Quicksand), quicksand_add_plugin and
# quicksand_add_plugin_test), then runs its own GoogleTest tests with ctest in that build.
set -euo pipefail
prefix=$1 example=$2 work=$3 launcher=${4:-}
rm -rf "$work" && mkdir -p "$work"
args=(-DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release)
[ -n "$launcher" ] && args+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")
cmake -S "$example" -B "$work/build" "${args[@]}" >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" -j 2 >"$work/build.log" 2>&1 || { tail -50 "$work/build.log"; exit 1; }
ctest --test-dir "$work/build" --output-on-failure -j 2 >"$work/ctest.log" 2>&1 || { cat "$work/ctest.log"; exit 1; }
count=$(grep -c "Test *#" "$work/ctest.log" || true)
[ "$count" -ge 2 ] || { echo "FAIL: the example ran $count tests"; cat "$work/ctest.log"; exit 1; }
echo "PASS: $(basename "$example") built against $prefix; $(tail -n 3 "$work/ctest.log" | grep 'tests passed')"
