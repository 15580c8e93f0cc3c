#!/usr/bin/env bash
# The shear-cell verification of issue 9, on the default example's layer: stress-controlled
# pressurization at tau = 0.90, 0.68 and 0.46 tau_ss under an undrained top, and 0.90 tau_ss
# under a drained one; prints each run's slip onset (plate faster than 0.01 m/s) against the
# pressure the layer's strength predicts, p_f = sigma_n - tau/mu_ss (layer-mean pressure), as a
# Markdown table. Two runs at a time; about 10 minutes on two cores.
# Usage: scripts/pressurization_check.sh [WORK=build/pressurization]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mkdir -p "${WORK:-$root/build/pressurization}" && cd "${WORK:-$root/build/pressurization}" && pwd)
example=$root/docs/examples/sheared_layer
cli=$root/build/bin/quicksand
tau_ss=8130 mu_ss=0.402
xz -dc "$example/layer.qsc.xz" > "$work/layer.qsc"
run() {  # name ratio rate top
  local tau
  tau=$(python3 -c "print(round($2 * $tau_ss))")
  "$cli" run "$example/pressurize.json" --from "$work/layer.qsc" --reset shear --reset rotation --output "$work/$1" \
    --overwrite --set /run/output/progress=none --set "/controllers/1/stress/value=$tau" \
    --set "/controllers/2/pressure/rate=$3" --set "/fluid/top=\"$4\"" --set /run/duration=1.5 \
    --set '/writers=[]' > "$work/$1.log" 2>&1
}
run u090 0.90 10000 undrained & run u068 0.68 30000 undrained & wait
run u046 0.46 30000 undrained & run d090 0.90 10000 drained & wait
python3 - "$work" "$tau_ss" "$mu_ss" <<'PY'
import json, sys
work, tau_ss, mu_ss = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
runs = [("u090", 0.90, 10000, "undrained"), ("u068", 0.68, 30000, "undrained"), ("u046", 0.46, 30000, "undrained"),
        ("d090", 0.90, 10000, "drained")]
print("| tau/tau_ss | top | dP/dt (Pa/s) | predicted p_f (Pa) | slip onset: t (s) | layer-mean p (Pa) | p_base (Pa) | off by |")
print("|---|---|---|---|---|---|---|---|")
for name, ratio, rate, top in runs:
    f = json.load(open(f"{work}/{name}/failure.json"))
    s = f.get("slip_onset")
    predicted = 20000 - ratio * tau_ss / mu_ss
    if not s:
        print(f"| {ratio:.2f} | {top} | {rate} | {predicted:.0f} | no slip | | | |")
        continue
    base = rate * (s["time_s"] - 0.02)
    print(f"| {ratio:.2f} | {top} | {rate} | {predicted:.0f} | {s['time_s']:.4f} | {s['p_Pa']:.0f} | {base:.0f} | "
          f"{(s['p_Pa'] - predicted) / predicted:+.1%} |")
PY
