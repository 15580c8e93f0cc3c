#!/usr/bin/env bash
# Follows the peers' deposition protocol (docs/examples/deposition_10k.json) and measures the
# settled bed as the peers' tools/dump2data.py does (the peer benchmark data are optional and not
# needed here): solid fraction of the core slab
# 3 d ... h - 3 d (h = max(z + r)) counted by centres, and the mean coordination number (centre
# distance < r_i + r_j, walls excluded) over all particles and over the core.
# Usage: scripts/deposition_check.sh [WORK_DIR] [extra --set arguments for the deposition]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cli=$root/build/bin/quicksand
work=${1:-deposition_check}
shift || true
mkdir -p "$work"
cd "$work"
"$cli" run "$root/docs/examples/deposition_10k.json" --output deposit --overwrite --set /run/output/progress=log "$@"
python3 - "$cli" <<'PY'
import json, subprocess, sys
cli = sys.argv[1]
d = 1e-3
text = open("deposit/settled.data").read()
box = {}
for line in text.splitlines():
    parts = line.split()
    if len(parts) == 4 and parts[2].endswith("lo"):
        box[parts[2][0]] = (float(parts[0]), float(parts[1]))
atoms = [l.split() for l in text.split("Atoms")[1].split("Velocities")[0].strip().splitlines()]
top = max(float(a[6]) + 0.5 * float(a[2]) for a in atoms)
lx, ly = box["x"][1] - box["x"][0], box["y"][1] - box["y"][0]
case = {
    "run": {"duration": 1e-9, "dem": {"time_step": 1e-9}, "output": {"every": 1, "progress": "none"}},
    "domain": {"lower": [0, 0, 0], "upper": [lx, ly, top + 2 * d], "periodic": [True, True, False]},
    "materials": {"glass": {"density": 2500, "youngs_modulus": 1e8, "poisson_ratio": 0.23}},
    "walls": [{"point": [0, 0, 0], "normal": [0, 0, 1], "material": "glass"}],
    "sources": [{"type": "lammps_data", "file": "deposit/settled.data", "material": "glass"}],
    "contact": {"type": "hertz_mindlin"},
    "probes": [{"type": "coordination", "region": {"lower": [-1, -1, 3 * d], "upper": [1, 1, top - 3 * d]}},
               {"type": "packing_fraction", "lower": [0, 0, 3 * d], "upper": [lx, ly, top - 3 * d]}],
}
json.dump(case, open("measure.json", "w"), indent=1)
subprocess.run([cli, "run", "measure.json", "--output", "measure", "--overwrite"], check=True)
z = open("measure/coordination.csv").read().splitlines()[1].split(",")
phi = open("measure/packing_fraction.csv").read().splitlines()[1].split(",")[1]
print(f"RESULT N={len(atoms)} bed_height/d={top / d:.2f} phi_core={float(phi):.4f} Z_all={float(z[3]):.3f} "
      f"Z_core={float(z[7]):.3f} Z_m={float(z[4]):.3f} rattlers={z[5]}")
print("peers: settled_10k_mu0.0 bed_height/d=14.6 phi_core=0.642 Z_all=5.08 Z_core=5.44; "
      "settled_10k_mu0.5 bed_height/d=15.8 phi_core=0.588 Z_all=4.35 Z_core=4.52")
PY
