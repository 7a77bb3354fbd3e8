#!/usr/bin/env bash
# Builds the kernel benchmarks (Release) and runs them; prints the Markdown
# summary table (scene, kernel steps/s, dense steps/s, ratio, target, met?).
# Every ratio compares medians measured in the same run, since the machine
# is shared and noisy.
#
#   bench/run_kernel_bench.sh [--callgrind] [benchmark flags...]
#
#   --callgrind   also count instructions per step (valgrind) for the chain
#                 and all-to-all scenes: a figure that load does not disturb.
#   SIXMAT_BENCH_BUILD_DIR  build tree (default: build/bench)
#
# The full benchmark output goes to stderr and to $BUILD/kernel_bench.log.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SIXMAT_BENCH_BUILD_DIR:-$root/build/bench}
callgrind=0
args=()
for a in "$@"; do
  if [[ $a == --callgrind ]]; then callgrind=1; else args+=("$a"); fi
done

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSIXMAT_BUILD_BENCH=ON >/dev/null
cmake --build "$build" -j"${SIXMAT_BENCH_JOBS:-2}" --target kernel_bench chain_steps >/dev/null

log=$build/kernel_bench.log
"$build/bench/kernel_bench" --benchmark_color=false "${args[@]}" | tee "$log" >&2

echo
sed -n '/^<!-- kernel_bench summary/,$p' "$log"

if (( callgrind )); then
  if ! command -v valgrind >/dev/null; then
    echo "valgrind not found: no instruction counts" >&2
    exit 1
  fi
  echo
  # Instruction counts do not depend on the load, so they also give a quiet
  # reading of terrain-size independence (same lattice phase: see kernel_bench.cc).
  echo "| scene | static particles | steps | instructions per step |"
  echo "|---|---:|---:|---:|"
  for spec in "chain 1800 20000" "all_to_all 1800 5000" "chain 1936 20000" "chain 100000 20000" \
              "chain 1000000 20000"; do
    read -r scene terrain steps <<<"$spec"
    out=$build/callgrind.$scene.$terrain.out
    valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$out" \
      "$build/bench/chain_steps" "$steps" --scene "$scene" --terrain "$terrain" >/dev/null 2>&1
    # "totals:" holds the instrumented count ("summary:" stays 0 with --instr-atstart=no).
    ir=$(sed -n 's/^\(summary\|totals\): *//p' "$out" | sort -n | tail -n 1)
    printf '| %s | %s | %s | %s |\n' "$scene" "$terrain" "$steps" "$(( ir / steps ))"
  done
  echo
  echo "Profiles: callgrind_annotate $build/callgrind.chain.1800.out"
fi
