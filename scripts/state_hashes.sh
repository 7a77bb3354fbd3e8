#!/usr/bin/env bash
# The final state of every world in worlds/ after 1,500 steps at 1, 2 and 3
# threads and under every SIMD variant this CPU runs (SIXMAT_SIMD), as
# sha256 of `sixmat run --dump-state` (16 hex digits), one line per run:
# `state_hashes.sh [SIXMAT] > hashes.txt`, lines `world threads variant hash`.
# Two builds that keep every bit print the same lines, and so do the
# variants of one build (docs/performance.md sections 10 and 11). The
# [output] tables are left out: only the state is compared.
# SIXMAT_HASH_VARIANTS="baseline avx2" limits the variants; SIXMAT_HASH_STEPS
# the steps.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$root/build/release/bin/sixmat}"
steps="${SIXMAT_HASH_STEPS:-1500}"
if [[ -n "${SIXMAT_HASH_VARIANTS:-}" ]]; then
  read -r -a variants <<< "$SIXMAT_HASH_VARIANTS"
else
  # The variants this CPU runs (core/simd.h: avx2, avx512f).
  flags="$(grep -m1 '^flags' /proc/cpuinfo 2>/dev/null || true)"
  variants=(baseline)
  [[ " $flags " == *" avx2 "* ]] && variants+=(avx2)
  [[ " $flags " == *" avx512f "* ]] && variants+=(avx512)
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for w in "$root"/worlds/*.toml; do
  name="$(basename "$w")"
  # Every table but [output]; relative names in the world stay as they were.
  awk '/^[[:space:]]*\[/ { skip = ($0 ~ /^[[:space:]]*\[output\]/) } !skip' "$w" > "$work/$name"
  for t in 1 2 3; do
    for v in "${variants[@]}"; do
      SIXMAT_SIMD="$v" "$bin" run "$work/$name" --steps "$steps" --threads "$t" --dump-state "$work/state.csv" \
        --quiet --out "$work/out" > /dev/null
      echo "$name $t $v $(sha256sum < "$work/state.csv" | cut -c1-16)"
    done
  done
done
