#!/usr/bin/env bash
# Installs what is missing (scripts/setup.sh) and builds the release preset:
# every target, or only the targets named (scripts/demo.sh names the program).
# usage: build.sh [TARGET...]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake --preset release >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build --preset release -j "$(nproc)" "${targets[@]}"
