#!/usr/bin/env bash
# A longer fuzz run than the suite's (docs/reliability.md#the-fuzz-test):
#   scripts/fuzz.sh [--count N] [--seed S] [--cli build/bin/quicksand] [other scripts/fuzz.py options]
# Mutants whose outcome is a finding are kept under fuzz_work/ for a look.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
cli="$here/../build/bin/quicksand"
args=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --cli) cli="$2"; shift 2 ;;
    *) args+=("$1"); shift ;;
  esac
done
exec python3 "$here/fuzz.py" --cli "$cli" --count 1000 --seed 1 --work fuzz_work --report fuzz_report.txt "${args[@]}"
