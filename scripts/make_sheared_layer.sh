#!/usr/bin/env bash
# Regenerates the default example's layer: runs docs/examples/sheared_layer/preshear.json on the
# peers' settled 10k bed (mu = 0.5), i.e. consolidation at 20 kPa and shear at
# 0.05 m/s to a strain of about 0.33 (about a minute on one core), stores its final stage
# checkpoint (checkpoints/stage.qsc: no ghosts or forces, only the contacts with history) as
# docs/examples/sheared_layer/layer.qsc.xz, and prints tau_ss (mean and standard deviation of
# tau over the second half of the shear) and the 0.90 tau_ss that pressurize.json applies.
# Needs the optional peer benchmark data (not part of this repository; PEERS, by default
# ../shared/peers beside the checkout); the shipped layer.qsc.xz makes it unnecessary otherwise.
# Usage: scripts/make_sheared_layer.sh [WORK=build/sheared_layer] [PEERS=../shared/peers]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mkdir -p "${WORK:-$root/build/sheared_layer}" && cd "${WORK:-$root/build/sheared_layer}" && pwd)
peers=${PEERS:-$root/../shared/peers}
example=$root/docs/examples/sheared_layer
gunzip -c "$peers/data/settled_10k_mu0.5.data.gz" > "$work/bed.data"
"$root/build/bin/quicksand" run "$example/preshear.json" --output "$work/preshear" --overwrite \
  --set "/sources/0/file=$work/bed.data"
xz -9e -c "$work/preshear/checkpoints/stage.qsc" > "$example/layer.qsc.xz"
python3 - "$work/preshear/shear.csv" <<'PY'
import csv, statistics, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if float(r["time_s"]) > 0.012]  # the shear stage
half = rows[len(rows) // 2:]
tau = [float(r["tau_Pa"]) for r in half]
sigma = statistics.mean(float(r["sigma_n_Pa"]) for r in half)
print(f"tau_ss = {statistics.mean(tau):.0f} Pa (sd {statistics.stdev(tau):.0f}) at sigma_n = {sigma:.0f} Pa, "
      f"mu_ss = {statistics.mean(tau) / sigma:.3f}; 0.90 tau_ss = {0.9 * statistics.mean(tau):.0f} Pa")
PY
ls -l "$example/layer.qsc.xz"
