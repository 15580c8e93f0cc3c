#!/usr/bin/env bash
# Communication per rank and substep of one case over MPI ranks, for the scaling model
# (scripts/scaling_model.py, docs/benchmarks.md "Ranks"): `mpirun -np P quicksand bench` on the
# peers' 100k bed at P = 2, 4, 8 ranks of one thread each. Oversubscribed on a small machine:
# the counts (messages, bytes, reductions) are what it measures there, not the times.
# Usage: scripts/bench_ranks.sh [RANKS="2 4 8"] [WORK=build/bench] [PEERS=../shared/peers]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=$(mkdir -p "${WORK:-$root/build/bench}" && cd "${WORK:-$root/build/bench}" && pwd)
peers=${PEERS:-$root/../shared/peers}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=1
[ -f "$work/settled_100k_mu0.0.data" ] || gunzip -c "$peers/data/settled_100k_mu0.0.data.gz" > "$work/settled_100k_mu0.0.data"
python3 "$root/scripts/peer_case.py" "$work/settled_100k_mu0.0.data" "$work/case_100k.json"
for p in ${RANKS:-2 4 8}; do
  mpirun --oversubscribe -np "$p" "$root/build/bin/quicksand" bench "$work/case_100k.json" --warmup 20 --steps 60 \
    --set /run/threads=1 | tee "$work/comm_np$p.txt"
done
