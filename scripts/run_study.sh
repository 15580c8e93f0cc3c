#!/usr/bin/env bash
# Runs (or resumes) a shipped study: scripts/run_study.sh reduced|full [quicksand study options].
# Copies docs/studies/NAME/*.json to build/studies/NAME and runs `quicksand study` there:
# packing, calibration, the 18 pressurization runs. The summary is
# build/studies/NAME/study_output/summary.md. QUICKSAND=path/to/quicksand runs another build
# (e.g. an installed copy, which later rebuilds leave alone).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
name=${1:?usage: scripts/run_study.sh reduced|full [quicksand study options]}
shift
[ -f "$root/docs/studies/$name/study.json" ] || { echo "run_study: no study docs/studies/$name" >&2; exit 2; }
work=$root/build/studies/$name
mkdir -p "$work"
cp "$root/docs/studies/$name"/*.json "$work/"
"${QUICKSAND:-$root/build/bin/quicksand}" study "$work/study.json" "$@"
