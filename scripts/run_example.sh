#!/usr/bin/env bash
# Builds Quicksand (installing what is missing) and runs the default example end to end into
# free_fall_output/ (replacing an earlier run of it).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
build/bin/quicksand run docs/examples/free_fall.json --output free_fall_output --overwrite
echo "outputs in free_fall_output/: resolved.json, run.log, timing.txt, energy.csv"
