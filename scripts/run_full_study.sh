#!/usr/bin/env bash
# Runs (or resumes) the full-size study (days on two cores: docs/studies.md) of docs/studies/full: copies its files to
# build/studies/full and runs `quicksand study` there (2 cases at a time): packing,
# calibration, the 18 pressurization runs (QUICKSAND=path/to/quicksand runs another build, e.g. an
# installed copy that later rebuilds leave alone). The summary is build/studies/full/study_output/summary.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$root/build/studies/full
mkdir -p "$work"
cp "$root"/docs/studies/full/*.json "$work/"
"${QUICKSAND:-$root/build/bin/quicksand}" study "$work/study.json" "$@"
