#!/usr/bin/env bash
# Builds Quicksand (installing what is missing) and runs the whole test suite with CTest.
set -euo pipefail
cd "$(dirname "$0")/.."
# The tests read the VTK output with VTK's own reader, draw a study's plots, check the editor
# case schema with an independent validator (python3-jsonschema) and run a study through a
# one-node SLURM cluster they start themselves (slurm-wlm, munge: scripts/slurm_cluster.sh).
QUICKSAND_EXTRA_PACKAGES="python3-vtk9 python3-matplotlib python3-jsonschema slurm-wlm munge" scripts/setup.sh
# setup.sh keeps configure quiet, so its one line about the optional peer data is repeated here.
shared=$(sed -n 's/^QUICKSAND_SHARED_DIR:PATH=//p' build/CMakeCache.txt)
[ -f "$shared/peers/data/settled_10k_mu0.5.data.gz" ] ||
  echo "test.sh: no optional peer data in $shared/peers: the 4 peer-bed checks are not registered (README, Optional peer data)"
# CTest's own last line is the total time; the pass/fail count is repeated after it, as the last.
set +e
# ctest runs as many tests at once as there are cores: each on one thread (the threads tests set
# their own counts), so that the runs do not oversubscribe the cores.
OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} ctest --test-dir build --output-on-failure -j "$(nproc)" | tee build/ctest_last.log
status=${PIPESTATUS[0]}
set -e
grep -E '^[0-9]+% tests passed' build/ctest_last.log || echo "test.sh: ctest ended with status $status before its summary"
exit "$status"
