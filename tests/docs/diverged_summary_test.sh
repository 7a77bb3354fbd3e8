#!/usr/bin/env bash
# docs/command_line.md says what a diverged run prints, and the program does
# it: the message naming step, entity and particle, then the summary of the
# steps done, exit status 1.
# usage: diverged_summary_test.sh SIXMAT SOURCE_DIR OUTDIR
set -u
sixmat=$1 src=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
said=$(tr '\n' ' ' <"$src/docs/command_line.md" | grep -oE '\(A run that diverges [^)]*\)' | tr -s ' ')
case "$said" in
  *"prints the summary of the steps it did"*) ;;
  *) echo "FAIL: docs/command_line.md says: '$said'"; exit 1 ;;
esac
"$sixmat" run "$src/tests/data/diverging_roller.toml" --out "$out" >"$out/run.txt" 2>&1
status=$?
[ "$status" -eq 1 ] || { echo "FAIL: exit $status, expected 1"; cat "$out/run.txt"; exit 1; }
grep -q "runtime failure: during step 32 .*entity 'roller'" "$out/run.txt" || { echo "FAIL: no message"; cat "$out/run.txt"; exit 1; }
grep -qE "^.*diverging_roller.toml: 32 steps \(t = " "$out/run.txt" || { echo "FAIL: no summary line"; cat "$out/run.txt"; exit 1; }
grep -qE "^roller +roller " "$out/run.txt" || { echo "FAIL: no entity table"; cat "$out/run.txt"; exit 1; }
echo "ok: $said"
