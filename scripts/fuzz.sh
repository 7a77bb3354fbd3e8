#!/usr/bin/env bash
# Builds the world-loader fuzz target (the fuzz preset: clang 14, libFuzzer,
# ASan + UBSan) and runs it on the seed corpus plus the corpus grown so far.
#   bash scripts/fuzz.sh [SECONDS] [libFuzzer options...]
# SECONDS defaults to 60 (what CI runs). Exits non-zero on a crash, leak,
# sanitizer report, timeout or out-of-memory; the input that caused it is
# left in build/fuzz/artifacts/ (add it to tests/data/ with a test).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
if [ -z "${CMAKE_CXX_COMPILER_LAUNCHER:-}" ] && command -v ccache > /dev/null; then
  export CMAKE_CXX_COMPILER_LAUNCHER=ccache
fi
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz -j"$(nproc)"
bash scripts/fuzz_corpus.sh build/fuzz/seeds
mkdir -p build/fuzz/corpus build/fuzz/artifacts
# One worker (the machine is shared); each input capped in time and memory.
# The first corpus folder is the one new inputs are written to.
build/fuzz/fuzz/world_loader_fuzz build/fuzz/corpus build/fuzz/seeds \
  -dict=fuzz/toml.dict -max_len=16384 -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
  -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix=build/fuzz/artifacts/ "$@"
