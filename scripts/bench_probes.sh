#!/usr/bin/env bash
# What each analysis probe costs at the paper's field-output rate (one sample every 1e-3 s of
# simulated time) on the reduced study's layer (docs/benchmarks.md, "Analysis probes").
# Runs docs/studies/reduced/pressurize.json from a calibration end state for a short segment,
# once with probe.shear alone and once with each other probe added, and prints each run's
# "probes" and "writers" shares of the wall time (timing.txt) and its wall time; last, the case
# as the study runs it (failure snapshots and writers included).
# Usage: scripts/bench_probes.sh STAGE_CHECKPOINT [SECONDS_SIMULATED (default 0.02)] [CLI]
#   STAGE_CHECKPOINT: the 20 kPa calibration's checkpoints/stage.qsc of the reduced study.
set -euo pipefail
cd "$(dirname "$0")/.."
stage=${1:?usage: scripts/bench_probes.sh STAGE_CHECKPOINT [SECONDS] [CLI]}
span=${2:-0.02}
cli=${3:-build/bin/quicksand}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
case = json.load(open("docs/studies/reduced/pressurize.json"))
shear = case["probes"][0]
assert shear["type"] == "shear"
variants = {"shear_only": [shear]}
for p in case["probes"][1:]:
    q = {k: v for k, v in p.items() if k != "failure_snapshots"}
    variants[p["type"]] = [shear, q]
variants["all"] = [shear] + [{k: v for k, v in p.items() if k != "failure_snapshots"} for p in case["probes"][1:]]
for name, probes in variants.items():
    c = dict(case)
    c["probes"] = probes
    c["writers"] = []
    json.dump(c, open(f"{work}/{name}.json", "w"))
# The case as the study runs it: every probe, the failure snapshots' state buffer, the writers.
json.dump(case, open(f"{work}/as_in_study.json", "w"))
print(" ".join(variants))
PY
printf '%-16s %10s %10s %10s %10s %10s\n' variant wall_s probes_s probes_% writers_s writers_%
for f in "$work"/*.json; do
  name=$(basename "$f" .json)
  "$cli" run "$f" --output "$work/$name.out" --from "$stage" --reset shear --reset rotation \
    --set /run/duration="$span" --set /run/output/progress=none --set /controllers/1/stress/value=6807.6 \
    --set /controllers/2/pressure/rate=168000.0 >/dev/null 2>&1
  awk -v n="$name" '$1 == "probes" {p = $3; s = $4} $1 == "writers" {w = $3; ws = $4} $1 == "total" {t = $2}
    END {printf "%-16s %10.2f %10.3f %10.3f %10.3f %10.3f\n", n, t, p, s, w, ws}' \
    "$work/$name.out/timing.txt"
done
