#!/usr/bin/env bash
# Regenerates the schema-derived part of docs/cases.md (between the generated markers) from the
# built CLI: `quicksand describe case --markdown` and `quicksand describe --all --markdown`.
# With --check, changes nothing and fails when docs/cases.md is out of date.
# Usage: scripts/gen_docs.sh [--check] [path/to/quicksand]
set -euo pipefail
cd "$(dirname "$0")/.."
check=0
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
cli=${1:-build/bin/quicksand}
doc=docs/cases.md
begin='<!-- generated:begin (scripts/gen_docs.sh) -->'
end='<!-- generated:end -->'

generated=$(mktemp)
trap 'rm -f "$generated" "$generated.new"' EXIT
{
  echo "$begin"
  echo
  echo "### The case file"
  echo
  env -u QUICKSAND_PLUGIN_PATH "$cli" describe case --markdown
  echo
  echo "## Registered types"
  echo
  echo "Each type's parameters, from its schema (schemas/<family>/<name>.schema.json)."
  echo
  env -u QUICKSAND_PLUGIN_PATH "$cli" describe --all --markdown
  echo "$end"
} >"$generated"

awk -v begin="$begin" -v end="$end" -v gen="$generated" '
  $0 == begin { while ((getline line < gen) > 0) print line; skipping = 1; next }
  $0 == end { skipping = 0; next }
  !skipping { print }' "$doc" >"$generated.new"

if ((check)); then
  if ! diff -u "$doc" "$generated.new"; then
    echo "docs/cases.md is out of date: run scripts/gen_docs.sh"
    exit 1
  fi
  echo "docs/cases.md is up to date"
else
  mv "$generated.new" "$doc"
fi
