#!/usr/bin/env bash
# Builds Quicksand (installing what is missing) and runs the whole test suite with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
# The tests read the VTK output with VTK's own reader and draw a study's plots.
QUICKSAND_EXTRA_PACKAGES="python3-vtk9 python3-matplotlib" scripts/setup.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
