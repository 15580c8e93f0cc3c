#!/usr/bin/env bash
# Runs (or resumes) the reduced study of docs/studies/reduced: copies its files to
# build/studies/reduced and runs `quicksand study` there (2 cases at a time): packing,
# calibration, the 18 pressurization runs (QUICKSAND=path/to/quicksand runs another build, e.g. an
# installed copy that later rebuilds leave alone). The summary is build/studies/reduced/study_output/summary.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$root/build/studies/reduced
mkdir -p "$work"
cp "$root"/docs/studies/reduced/*.json "$work/"
"${QUICKSAND:-$root/build/bin/quicksand}" study "$work/study.json" "$@"
