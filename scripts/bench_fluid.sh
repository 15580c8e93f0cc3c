#!/usr/bin/env bash
# The cost of the pore fluid in the reference paper's geometry: the peers' settled 100k bed
# (50 d x 50 d x 39 d) run dry, with darcy_compressible and with
# vans_incompressible (cells of about 3 d, 100 DEM substeps per fluid step, a basal ramp under an
# undrained top), interleaved, on each thread count of THREADS, printing the phase split of
# `quicksand bench` as a Markdown table.
# Needs a built tree (scripts/setup.sh) and the optional peer benchmark data (not part of this
# repository; PEERS, by default ../shared/peers beside the checkout).
# Usage: scripts/bench_fluid.sh [REPS=2] [THREADS="1 2"] [WORK=build/bench_fluid] [PEERS=../shared/peers]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
reps=${REPS:-2}
threads=${THREADS:-"1 2"}
work=$(mkdir -p "${WORK:-$root/build/bench_fluid}" && cd "${WORK:-$root/build/bench_fluid}" && pwd)
peers=${PEERS:-$root/../shared/peers}
cli=$root/build/bin/quicksand
gunzip -c "$peers/data/settled_100k_mu0.0.data.gz" > "$work/bed.data"
python3 "$root/scripts/peer_case.py" "$work/bed.data" "$work/dry.json"
python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
dry = json.load(open(f"{work}/dry.json"))
top = dry["domain"]["upper"][2]
for solver, drag in (("darcy_compressible", None), ("vans_incompressible", "gidaspow")):
    case = dict(dry)
    case["run"] = dict(dry["run"], fluid={"time_step": 100 * 2.7e-6, "adaptive": False})
    case["grid"] = {"cell_size": 0.003, "bottom": {"z": 0}, "top": {"z": top}}
    case["fluid"] = {"type": solver, "top": "undrained", "base_pressure": {"type": "ramp", "rate": 798}}
    case["coupling"] = {"type": "smoothed"}
    if drag:
        case["drag"] = {"type": drag}
    json.dump(case, open(f"{work}/{solver}.json", "w"), indent=1)
PY
for rep in $(seq 1 "$reps"); do
  for t in $threads; do
    for c in dry darcy_compressible vans_incompressible; do
      steps="2 10"; [ "$c" = dry ] && steps="200 1000"  # the same 1000 timed DEM steps
      read -r warm timed <<<"$steps"
      "$cli" bench "$work/$c.json" --warmup "$warm" --steps "$timed" --set /run/threads="$t" | tee "$work/$c.t$t.rep$rep.txt"
    done
  done
done
python3 - "$work" "$reps" "$threads" <<'PY'
import re, statistics, sys
work, reps, threads = sys.argv[1], int(sys.argv[2]), sys.argv[3].split()
def field(text, key):
    return float(re.search(key + r"=(\S+)", text).group(1))
print("| run | threads | particle-steps/s | vs 1 thread | seconds | neighbour | contact | integration | fluid solver | coupling | other | fluid + coupling / step |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
one = {}
for c in ("dry", "darcy_compressible", "vans_incompressible"):
    for t in threads:
        runs = [open(f"{work}/{c}.t{t}.rep{r}.txt").read() for r in range(1, reps + 1)]
        med = lambda k: statistics.median(field(x, k) for x in runs)
        rate = med("particle_steps_per_s")
        if t == "1":
            one[c] = rate
        ratio = f"{rate / one[c]:.2f}" if c in one else "-"
        print(f"| {c} | {t} | {rate:.3g} | {ratio} | {med('seconds'):.2f} | {med('neighbour_s'):.2f} | {med('contact_s'):.2f} | "
              f"{med('integration_s'):.2f} | {med('fluid_s'):.3f} | {med('coupling_s'):.3f} | {med('other_s'):.2f} | "
              f"{(med('fluid_s') + med('coupling_s')) / med('seconds'):.1%} |")
print(f"\nmedians of {reps} repeats, one sitting")
PY
