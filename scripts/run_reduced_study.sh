#!/usr/bin/env bash
# The reduced study (about an hour on two cores): scripts/run_study.sh reduced.
exec "$(dirname "$0")/run_study.sh" reduced "$@"
