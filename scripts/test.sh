#!/usr/bin/env bash
# Builds Quicksand (installing what is missing) and runs the whole test suite with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
# The tests read the VTK output with VTK's own reader, draw a study's plots and check the editor
# case schema with an independent validator (python3-jsonschema).
QUICKSAND_EXTRA_PACKAGES="python3-vtk9 python3-matplotlib python3-jsonschema" scripts/setup.sh
# CTest's own last line is the total time; the pass/fail count is repeated after it, as the last.
set +e
ctest --test-dir build --output-on-failure -j "$(nproc)" | tee build/ctest_last.log
status=${PIPESTATUS[0]}
set -e
grep -E '^[0-9]+% tests passed' build/ctest_last.log || echo "test.sh: ctest ended with status $status before its summary"
exit "$status"
