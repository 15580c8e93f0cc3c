#!/usr/bin/env bash
# Measures the full-size study's cost: runs its packing case whole (the 108k deposition), then
# 20 ms of its calibration at 20 kPa (10 ms of consolidation, the start of the shear) and 20 ms
# of a pressurization from that state (undrained, 0.9 x the reduced study's tau_ss ratio), and
# prints the wall time per simulated second of each, on one core. Outputs under
# build/studies/full_segment. QUICKSAND=path/to/quicksand runs another build.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
qs=${QUICKSAND:-$root/build/bin/quicksand}
work=$root/build/studies/full_segment
study=$root/docs/studies/full
mkdir -p "$work"
timed() {  # timed NAME SIMULATED_SECONDS quicksand-arguments...
  local name=$1 simulated=$2; shift 2
  local start end
  start=$(date +%s.%N)
  "$qs" run "$@" --output "$work/$name" --overwrite --set /run/output/progress=none > "$work/$name.log" 2>&1
  end=$(date +%s.%N)
  python3 - "$name" "$simulated" "$start" "$end" "$work/$name/resolved.json" <<'PY'
import json, sys
name, simulated, start, end, record = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
d = json.load(open(record))["provenance"]["derived"]
wall = end - start
print(f"{name}: {d['particles']} particles, {simulated:g} s simulated, DEM step {d['dem_time_step_s']:.4g} s, "
      f"{wall:.0f} s wall = {wall / simulated / 3600:.2f} h per simulated second")
PY
}
timed packing 0.08 "$study/pack.json"
timed calibration 0.02 "$study/calibrate.json" --set "/sources/0/file=\"$work/packing/settled.data\"" \
  --set /run/duration=0.02 --set /run/checkpoint/stage_at_end=true
timed pressurization 0.02 "$study/pressurize.json" --from "$work/calibration/checkpoints/stage.qsc" \
  --reset shear --reset rotation --set /run/duration=0.02 --set /controllers/1/stress/value=5000 \
  --set /controllers/2/pressure/start=0.005
