#!/usr/bin/env bash
# valgrind memcheck on a short run (with a checkpoint) and on resuming it:
# no invalid read or write, no use of an uninitialised value, no leak
# (definite or indirect). Suppressions: tests/valgrind.supp.
# usage: valgrind_test.sh SIXMAT WORLD OUTDIR SUPPRESSIONS
set -u
sixmat=$1 world=$2 out=$3 supp=$4
rm -rf "$out" && mkdir -p "$out"
memcheck=(valgrind --tool=memcheck --error-exitcode=99 --leak-check=full
          --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect
          --suppressions="$supp" --quiet)
"${memcheck[@]}" "$sixmat" run "$world" --steps 200 --threads 2 --out "$out" --quiet \
  --checkpoint "$out/run.ckpt" || { echo "FAIL: memcheck on run (exit $?)"; exit 1; }
"${memcheck[@]}" "$sixmat" resume "$out/run.ckpt" --steps 50 --quiet \
  || { echo "FAIL: memcheck on resume (exit $?)"; exit 1; }
echo "memcheck: no errors in 200 steps and a resume of 50"
