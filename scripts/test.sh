#!/usr/bin/env bash
# Builds Quicksand (installing what is missing) and runs the whole test suite with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
# The tests read the VTK output with VTK's own reader, draw a study's plots and check the editor
# case schema with an independent validator (python3-jsonschema).
QUICKSAND_EXTRA_PACKAGES="python3-vtk9 python3-matplotlib python3-jsonschema" scripts/setup.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
