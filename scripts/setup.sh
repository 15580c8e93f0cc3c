#!/usr/bin/env bash
# Installs the Debian packages Quicksand needs (only those missing), then configures and builds
# into build/ (Release). Idempotent: quick when everything is present and up to date.
# Usage: scripts/setup.sh [extra cmake arguments, e.g. -DQUICKSAND_NATIVE=ON]
# QUICKSAND_EXTRA_PACKAGES adds Debian packages (scripts/test.sh adds what the tests read with);
# QUICKSAND_BUILD_TARGET builds one target instead of everything (scripts/run_example.sh:
# quicksand_runtime, the CLI and its plugins without the tests).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make libeigen3-dev libboost-dev libboost-filesystem-dev
          libboost-program-options-dev libspdlog-dev libfmt-dev nlohmann-json3-dev
          libgtest-dev libgmock-dev libvalijson-dev xz-utils python3 libopenmpi-dev openmpi-bin
          ${QUICKSAND_EXTRA_PACKAGES:-})
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build -j "$(nproc)" ${QUICKSAND_BUILD_TARGET:+--target "$QUICKSAND_BUILD_TARGET"}
