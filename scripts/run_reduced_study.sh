#!/usr/bin/env bash
# Runs (or resumes) the reduced study of docs/studies/reduced: copies it to build/studies/reduced
# with the default example's layer decompressed beside it, then `quicksand study` (2 cases at a
# time). The summary is build/studies/reduced/study_output/summary.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$root/build/studies/reduced
mkdir -p "$work"
cp "$root"/docs/studies/reduced/*.json "$work/"
[ -f "$work/layer.qsc" ] || xz -dc "$root/docs/examples/sheared_layer/layer.qsc.xz" > "$work/layer.qsc"
"$root/build/bin/quicksand" study "$work/study.json" "$@"
