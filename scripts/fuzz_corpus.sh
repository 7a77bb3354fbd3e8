#!/usr/bin/env bash
# Collects the fuzz seed corpus: every world file in worlds/ and every file in
# tests/data/ (the good and the bad ones), into the folder given (default
# build/fuzz/seeds). Each seed keeps its origin in its name.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/fuzz/seeds}
rm -rf "$out"
mkdir -p "$out"
n=0
for f in worlds/*.toml tests/data/*; do
  [ -f "$f" ] || continue
  cp "$f" "$out/$(echo "$f" | tr '/' '_')"
  n=$((n + 1))
done
echo "fuzz_corpus.sh: $n seed files in $out"
