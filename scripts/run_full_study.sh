#!/usr/bin/env bash
# The full-size study (days on two cores: docs/studies.md): scripts/run_study.sh full.
exec "$(dirname "$0")/run_study.sh" full "$@"
