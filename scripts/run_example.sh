#!/usr/bin/env bash
# Builds Quicksand (installing what is missing) and runs the default example end to end: the
# pre-sheared layer of docs/examples/sheared_layer/layer.qsc.xz held at tau = 0.90 tau_ss under
# sigma_n = 20 kPa with an undrained top while the base pore pressure rises at 10 kPa/s, until it
# fails and slips 2 mm (a few minutes). Output in sheared_layer_output/ (replacing an earlier run).
set -euo pipefail
cd "$(dirname "$0")/.."
QUICKSAND_BUILD_TARGET=quicksand_runtime scripts/setup.sh
example=docs/examples/sheared_layer
mkdir -p build/sheared_layer
xz -dc "$example/layer.qsc.xz" > build/sheared_layer/layer.qsc
build/bin/quicksand run "$example/pressurize.json" --from build/sheared_layer/layer.qsc --reset shear --reset rotation \
  --output sheared_layer_output --overwrite
python3 - sheared_layer_output <<'PY'
import csv, json, sys
out = sys.argv[1]
f = json.load(open(f"{out}/failure.json"))
rows = list(csv.DictReader(open(f"{out}/shear.csv")))
print(f"outputs in {out}/: shear.csv (tau, sigma_n, p, mu_app, slip), failure.json, fluid_audit.csv, fluid_profiles.csv,")
print("  vtk/ with particles.pvd, contacts.pvd and fluid.pvd for ParaView, resolved.json, run.log, timing.txt")
s = f.get("slip_onset")
if s:
    print(f"slip onset at t = {s['time_s']:.4f} s (plate faster than {s['speed_m_s']} m/s): layer-mean pore pressure "
          f"{s['p_Pa']:.0f} Pa, mu_app = {s['mu_app']:.3f}; the layer's strength predicts p_f = "
          f"sigma_n - tau/mu_ss = 20000 - 7317/0.402 = 1800 Pa")
if f.get("failed"):
    print(f"friction drop: mu_app peaked at {f['mu_app_peak']:.3f} at t = {f['time_s']:.4f} s (p = {f['p_f_Pa']:.0f} Pa) "
          f"and dropped by {f['friction_drop']:.3f}")
else:
    print("no friction drop of 0.01 before the run stopped")
print(f"ended at t = {float(rows[-1]['time_s']):.4f} s with {float(rows[-1]['shear_displacement_m']) * 1000:.2f} mm of slip")
PY
