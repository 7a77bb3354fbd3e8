#!/usr/bin/env bash
# The whole CTest suite under AddressSanitizer + UndefinedBehaviorSanitizer
# (the asan preset of CMakePresets.json: any invalid access, leak or undefined
# behaviour fails its test). A second full build, in build/asan.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
start=$(date +%s)
cmake --preset asan >/dev/null
cmake --build --preset asan -j "$(nproc)"
built=$(date +%s)
ctest --preset asan -j "$(nproc)" "$@"
echo "asan: build $((built - start)) s, tests $(($(date +%s) - built)) s"
