#!/usr/bin/env bash
# Builds Quicksand (installing what is missing) and runs the whole test suite with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
# The tests read the VTK output with VTK's own reader.
QUICKSAND_EXTRA_PACKAGES="python3-vtk9" scripts/setup.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
