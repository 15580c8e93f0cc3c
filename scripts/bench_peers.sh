#!/usr/bin/env bash
# DEM throughput side by side with LIGGGHTS and LAMMPS (Debian packages) on the peers' settled
# beds, in one sitting: for each repeat and bed size, the peers' own bench run
# (their driver, 1 rank) and `quicksand bench` with the same model and step counts, then medians
# and ratios as a Markdown table. Needs a built tree (scripts/setup.sh) and the optional peer
# benchmark data with their driver (not part of this repository; PEERS, by default
# ../shared/peers beside the checkout).
# Usage: scripts/bench_peers.sh [SIZES="10k 50k 100k"] [REPS=3] [WORK=build/bench] [PEERS=../shared/peers]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sizes=${SIZES:-"10k 50k 100k"}
reps=${REPS:-3}
work=$(mkdir -p "${WORK:-$root/build/bench}" && cd "${WORK:-$root/build/bench}" && pwd)
peers_src=${PEERS:-$root/../shared/peers}
cli=$root/build/bin/quicksand

missing=()
for p in liggghts lammps openmpi-bin; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  sudo=""; [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The peers' folder is read-only: work on a copy, with the beds unpacked.
rm -rf "$work/peers" && cp -r "$peers_src" "$work/peers" && chmod -R u+w "$work/peers"
gunzip -kf "$work/peers"/data/*.data.gz

steps_of() { case $1 in 10k) echo "2000 10000";; 50k) echo "2000 2000";; 100k) echo "1000 1000";; esac; }

# Our case for a bed: scripts/peer_case.py (the peers' common.liggghts settings).
make_case() { python3 "$root/scripts/peer_case.py" "$1" "$2"; }

for rep in $(seq 1 "$reps"); do
  for size in $sizes; do
    read -r neq nrun <<<"$(steps_of "$size")"
    for code in liggghts lammps; do
      (cd "$work/peers" && ./run_bench.sh bench "$code" "$size" 1 "$rep" > /dev/null)
      cp "$work/peers/logs/bench_${code}_${size}_mu0.0_np1_rep${rep}.log" "$work/"
    done
    make_case "$work/peers/data/settled_${size}_mu0.0.data" "$work/case_${size}.json"
    "$cli" bench "$work/case_${size}.json" --warmup "$neq" --steps "$nrun" | tee "$work/bench_quicksand_${size}_rep${rep}.txt"
    # The same binary with its run-time AVX2 contact path switched off (the scalar path).
    QUICKSAND_NO_AVX2=1 "$cli" bench "$work/case_${size}.json" --warmup "$neq" --steps "$nrun" |
      tee "$work/bench_scalar_${size}_rep${rep}.txt"
  done
done

python3 - "$work" "$sizes" <<'PY'
import glob, os, re, statistics, sys
work, sizes = sys.argv[1], sys.argv[2].split()
def peer(path):
    t = open(path).read().split("TIMED_RUN_BEGIN", 1)[1]
    m = re.search(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", t)
    sec, steps, n = float(m.group(1)), int(m.group(2)), int(m.group(3))
    return n * steps / sec
def ours(path):
    line = open(path).read()
    return float(re.search(r"particle_steps_per_s=(\S+)", line).group(1)), line
print("| bed | N | LIGGGHTS 1 core | LAMMPS 1 core | quicksand 1 core | quicksand / best peer | quicksand, scalar path | scalar / best peer | quicksand phase split (neighbour / contact / integration s) | Z at end (quicksand) | peak memory per particle |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for size in sizes:
    lig = [peer(p) for p in sorted(glob.glob(f"{work}/bench_liggghts_{size}_mu0.0_np1_rep*.log"))]
    lmp = [peer(p) for p in sorted(glob.glob(f"{work}/bench_lammps_{size}_mu0.0_np1_rep*.log"))]
    qs = [ours(p) for p in sorted(glob.glob(f"{work}/bench_quicksand_{size}_rep*.txt"))]
    sc = [ours(p)[0] for p in sorted(glob.glob(f"{work}/bench_scalar_{size}_rep*.txt"))]
    if not (lig and lmp and qs and sc):
        continue
    m_lig, m_lmp, m_qs = statistics.median(lig), statistics.median(lmp), statistics.median([q[0] for q in qs])
    m_sc, best = statistics.median(sc), max(m_lig, m_lmp)
    last = qs[-1][1]
    get = lambda k: re.search(k + r"=(\S+)", last).group(1)
    print(f"| {size} | {get('particles')} | {m_lig:.3g} | {m_lmp:.3g} | {m_qs:.3g} | {m_qs / best:.2f} | {m_sc:.3g} | "
          f"{m_sc / best:.2f} | {get('neighbour_s')} / {get('contact_s')} / {get('integration_s')} | {get('Z')} | "
          f"{float(get('bytes_per_particle')) / 1000:.1f} kB |")
print(f"\nmedians of {len(qs)} repeats, particle-steps per second, one sitting")
PY
