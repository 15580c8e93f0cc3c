#!/usr/bin/env bash
# DEM throughput side by side with LIGGGHTS and LAMMPS (Debian packages) on the peers' settled
# beds, in one sitting: for each repeat, bed size and core count, the peers' own bench run
# (their driver, on that many MPI ranks) and `quicksand bench` with the same model and step
# counts on that many threads, then medians and ratios as a Markdown table. Needs a built tree
# (scripts/setup.sh) and the optional peer benchmark data with their driver (not part of this
# repository; PEERS, by default ../shared/peers beside the checkout). SCALAR=1 adds the scalar
# contact path (QUICKSAND_NO_AVX2=1) on one thread; RANKS=1 adds quicksand over that many MPI ranks
# of one thread each (an MPI build).
# Usage: scripts/bench_peers.sh [SIZES="10k 50k 100k"] [CORES="1 2"] [REPS=3] [SCALAR=0] [RANKS=0] [WORK=build/bench] [PEERS=../shared/peers]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sizes=${SIZES:-"10k 50k 100k"}
reps=${REPS:-3}
cores=${CORES:-"1 2"}
scalar=${SCALAR:-0}
ranks=${RANKS:-0}  # 1: also quicksand over np MPI ranks of one thread each (an MPI build)
# The peers' driver starts mpirun for more than one rank; this machine's sessions run as root.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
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
    make_case "$work/peers/data/settled_${size}_mu0.0.data" "$work/case_${size}.json"
    for np in $cores; do
      for code in liggghts lammps; do
        (cd "$work/peers" && ./run_bench.sh bench "$code" "$size" "$np" "$rep" > /dev/null)
        cp "$work/peers/logs/bench_${code}_${size}_mu0.0_np${np}_rep${rep}.log" "$work/"
      done
      "$cli" bench "$work/case_${size}.json" --warmup "$neq" --steps "$nrun" --set /run/threads="$np" |
        tee "$work/bench_quicksand_${size}_np${np}_rep${rep}.txt"
      if [ "$ranks" = 1 ] && [ "$np" -gt 1 ]; then
        mpirun --bind-to core -np "$np" "$cli" bench "$work/case_${size}.json" --warmup "$neq" --steps "$nrun" \
          --set /run/threads=1 | tee "$work/bench_qsranks_${size}_np${np}_rep${rep}.txt"
      fi
    done
    if [ "$scalar" = 1 ]; then  # the same binary with its run-time AVX2 contact path switched off
      QUICKSAND_NO_AVX2=1 "$cli" bench "$work/case_${size}.json" --warmup "$neq" --steps "$nrun" --set /run/threads=1 |
        tee "$work/bench_scalar_${size}_rep${rep}.txt"
    fi
  done
done

python3 - "$work" "$sizes" "$cores" <<'PY'
import glob, os, re, statistics, sys
work, sizes, cores = sys.argv[1], sys.argv[2].split(), sys.argv[3].split()
def peer(path):
    t = open(path).read().split("TIMED_RUN_BEGIN", 1)[1]
    m = re.search(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms", t)
    sec, steps, n = float(m.group(1)), int(m.group(2)), int(m.group(3))
    return n * steps / sec
def ours(path):
    line = open(path).read()
    return float(re.search(r"particle_steps_per_s=(\S+)", line).group(1)), line
def median(paths, read):
    values = [read(p) for p in sorted(glob.glob(paths))]
    return values
print("| bed | N | cores | LIGGGHTS (ranks) | LAMMPS (ranks) | quicksand (threads) | quicksand / best peer | quicksand vs its 1 thread | quicksand phase split (neighbour / contact / integration s) | Z at end (quicksand) | peak memory per particle | quicksand (MPI ranks x 1 thread) | ranks / best peer |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
one = {}
for size in sizes:
    for np in cores:
        lig = median(f"{work}/bench_liggghts_{size}_mu0.0_np{np}_rep*.log", peer)
        lmp = median(f"{work}/bench_lammps_{size}_mu0.0_np{np}_rep*.log", peer)
        qs = median(f"{work}/bench_quicksand_{size}_np{np}_rep*.txt", ours)
        if not (lig and lmp and qs):
            continue
        m_lig, m_lmp, m_qs = statistics.median(lig), statistics.median(lmp), statistics.median([q[0] for q in qs])
        best = max(m_lig, m_lmp)
        if np == "1":
            one[size] = m_qs
        elif not qs:
            continue
        scaling = f"{m_qs / one[size]:.2f}" if size in one else "-"
        last = qs[-1][1]
        get = lambda k: re.search(k + r"=(\S+)", last).group(1)
        qr = median(f"{work}/bench_qsranks_{size}_np{np}_rep*.txt", ours)
        m_qr = statistics.median([q[0] for q in qr]) if qr else None
        ranks_cols = f"{m_qr:.3g} | {m_qr / best:.2f}" if m_qr else "- | -"
        print(f"| {size} | {get('particles')} | {np} | {m_lig:.3g} | {m_lmp:.3g} | {m_qs:.3g} | {m_qs / best:.2f} | {scaling} | "
              f"{get('neighbour_s')} / {get('contact_s')} / {get('integration_s')} | {get('Z')} | "
              f"{float(get('bytes_per_particle')) / 1000:.1f} kB | {ranks_cols} |")
    sc = median(f"{work}/bench_scalar_{size}_rep*.txt", ours)
    if sc:
        print(f"| {size} | scalar path, 1 thread | 1 | | | {statistics.median([q[0] for q in sc]):.3g} | | | | | |")
print(f"\nmedians of {len(glob.glob(work + '/bench_quicksand_*_np1_rep*.txt')) // max(1, len(sizes))} repeats, particle-steps per second, one sitting")
PY
