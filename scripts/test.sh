#!/usr/bin/env bash
# From a fresh Debian 12 machine to a passing test suite: install, build, test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --preset release -j "$(nproc)" "$@"
