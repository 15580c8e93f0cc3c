#!/usr/bin/env bash
# Regenerates the schema-derived parts of docs/ (between the generated markers) from the built
# CLI: docs/cases.md from `quicksand describe case --markdown` and `quicksand describe --all
# --markdown`, docs/studies.md from `quicksand describe study --markdown`.
# With --check, changes nothing and fails when a page is out of date.
# Usage: scripts/gen_docs.sh [--check] [path/to/quicksand]
set -euo pipefail
cd "$(dirname "$0")/.."
check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
cli=${1:-build/bin/quicksand}
begin='<!-- generated:begin (scripts/gen_docs.sh) -->'
end='<!-- generated:end -->'
generated=$(mktemp)
trap 'rm -f "$generated" "$generated.new"' EXIT
stale=0

describe() { env -u QUICKSAND_PLUGIN_PATH "$cli" describe "$@" --markdown; }

# replace DOC [BEGIN]: puts $generated between the markers of DOC (BEGIN, by default $begin, and
# $end) or checks that it is there.
replace() {
  local doc=$1 begin=${2:-$begin}
  awk -v begin="$begin" -v end="$end" -v gen="$generated" '
    $0 == begin { while ((getline line < gen) > 0) print line; skipping = 1; next }
    skipping && $0 == end { skipping = 0; next }
    !skipping { print }' "$doc" >"$generated.new"
  if ((check)); then
    if diff -u "$doc" "$generated.new"; then echo "$doc is up to date"; else echo "$doc is out of date: run scripts/gen_docs.sh"; stale=1; fi
  else
    mv "$generated.new" "$doc"
  fi
}

{
  echo "$begin"
  echo
  echo "### The case file"
  echo
  describe case
  echo
  echo "## Registered types"
  echo
  echo "Each type's parameters, from its schema (schemas/<family>/<name>.schema.json)."
  echo
  describe --all
  echo "$end"
} >"$generated"
replace docs/cases.md

{
  echo "$begin"
  echo
  describe study
  echo "$end"
} >"$generated"
replace docs/studies.md

# The full-size study's SLURM jobs at 4 nodes x 64 ranks (docs/studies.md, "On a cluster"): the
# first case of each stage as --dry-run prints it, the paths as in a checkout at /home/you/quicksand.
slurm_begin='<!-- generated:begin slurm-jobs (scripts/gen_docs.sh) -->'
here=$(pwd)
binary=$(readlink -f "$cli")
{
  echo "$slurm_begin"
  echo
  echo '```'
  echo "\$ quicksand study docs/studies/full/study.json --launcher slurm --nodes-per-case 4 --ranks-per-case 256 \\"
  echo "    --srun \"srun --mpi=pmix\" --time-limit 4:00:00 --partition compute --account ACCOUNT --jobs 4 --dry-run"
  env -u QUICKSAND_PLUGIN_PATH "$cli" study docs/studies/full/study.json --launcher slurm --nodes-per-case 4 --ranks-per-case 256 \
    --srun "srun --mpi=pmix" --time-limit 4:00:00 --partition compute --account ACCOUNT --jobs 4 --dry-run |
    sed -e "s|$binary|/home/you/quicksand/build/bin/quicksand|g" -e "s|$here|/home/you/quicksand|g" |
    awk '/^stage / { print; first = 1; n = 0; next }
         /^  [^ ]/ { n++; if (n > 1) { first = 0; if (n == 2) print "  ... (the other cases: the same script with their own names and --set values)" } }
         first { print }'
  echo '```'
  echo "$end"
} >"$generated"
replace docs/studies.md "$slurm_begin"
exit $stale
