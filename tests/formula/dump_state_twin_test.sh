#!/usr/bin/env bash
# The formula worlds' --dump-state equals their C++ twins' byte for byte
# (every number printed %.17g: the same doubles): Inchworm for 2,000 steps
# on the flat road and on Rough Road, Roller for 500 with either rim.
# usage: dump_state_twin_test.sh SIXMAT SOURCE_DIR
set -u
sixmat=$1 src=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
failures=0
# The worlds without their [output] tables (no pictures or animations to
# make: only the final states matter here), beside their entities.
mkdir -p "$out/worlds"
cp -r "$src/worlds/entities" "$out/worlds/"
for w in inchworm_flat inchworm_rough_road roller_flat; do
  for f in "$w" "formula_$w"; do sed '/^\[output\]/,$d' "$src/worlds/$f.toml" >"$out/worlds/$f.toml"; done
done

twin() {  # twin NAME STEPS CPP_WORLD FORMULA_WORLD [--set ...]
  local name=$1 steps=$2 cpp=$3 formula=$4
  shift 4
  "$sixmat" run "$out/worlds/$cpp" --steps "$steps" --quiet --out "$out/$name-cpp" --dump-state "$out/$name-cpp.csv" "$@" \
    || { echo "FAIL: $name: the C++ run exited $?"; failures=$((failures + 1)); return; }
  "$sixmat" run "$out/worlds/$formula" --steps "$steps" --quiet --out "$out/$name-formula" \
    --dump-state "$out/$name-formula.csv" "$@" \
    || { echo "FAIL: $name: the formula run exited $?"; failures=$((failures + 1)); return; }
  if cmp -s "$out/$name-cpp.csv" "$out/$name-formula.csv"; then
    echo "ok $name: $(wc -l <"$out/$name-cpp.csv") rows, the same bytes"
  else
    echo "FAIL: $name: the dumps differ"; diff "$out/$name-cpp.csv" "$out/$name-formula.csv" | head -5
    failures=$((failures + 1))
  fi
}

twin inchworm_flat 2000 inchworm_flat.toml formula_inchworm_flat.toml
twin inchworm_rough_road 2000 inchworm_rough_road.toml formula_inchworm_rough_road.toml
twin roller_paper 500 roller_flat.toml formula_roller_flat.toml --set 'entity.roller.rim="paper"'
twin roller_distinct 500 roller_flat.toml formula_roller_flat.toml --set 'entity.roller.rim="distinct"'

[ "$failures" -eq 0 ] || exit 1
