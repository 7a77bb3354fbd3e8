#!/usr/bin/env bash
# `sixmat check` and `sixmat run` refuse a world whose formula entity is
# corrupted, with exit 2 and the formula file's line:col and a caret, before
# any step: one corruption per kind of error.
# usage: cli_refusals_test.sh SIXMAT SOURCE_DIR
set -u
sixmat=$1 src=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

good=$src/worlds/entities/inchworm.formula
mkdir -p "$out/entities"
sed 's/entities\/inchworm.formula/entities\/bad.formula/' "$src/worlds/formula_inchworm_flat.toml" >"$out/world.toml"
sed -i 's/^steps = .*/steps = 5/' "$out/world.toml"

# corrupt NAME 'FROM' 'TO' LINE:COL WORDS: the good file with FROM replaced by TO.
corrupt() {
  local name=$1 from=$2 to=$3 place=$4 words=$5
  grep -qF -- "$from" "$good" || { fail "$name: '$from' is not in the formula file"; return; }
  FROM="$from" TO="$to" /usr/bin/python3 -c '
import os, sys
s = open(sys.argv[1]).read()
open(sys.argv[2], "w").write(s.replace(os.environ["FROM"], os.environ["TO"], 1))' "$good" "$out/entities/bad.formula"
  for command in check run; do
    if [ "$command" = check ]; then
      "$sixmat" check "$out/world.toml" >"$out/$name.out" 2>"$out/$name.err"
    else
      "$sixmat" run "$out/world.toml" --quiet --out "$out/run" >"$out/$name.out" 2>"$out/$name.err"
    fi
    local status=$?
    if [ "$status" -ne 2 ]; then fail "$name ($command): exit $status, expected 2"; cat "$out/$name.err"; continue; fi
    grep -qF -- "bad.formula:$place: $words" "$out/$name.err" \
      || { fail "$name ($command): no 'bad.formula:$place: $words'"; cat "$out/$name.err"; continue; }
    grep -q '^ *\^$' "$out/$name.err" || { fail "$name ($command): no caret line"; cat "$out/$name.err"; continue; }
  done
  [ -e "$out/run/formula_inchworm_flat.xyz" ] && fail "$name: a trajectory was written"
  echo "ok $name: $(head -1 "$out/$name.err")"
}

line_of() { grep -nF -- "$1" "$good" | head -1 | cut -d: -f1; }
r=$(line_of 'R body = muscle')
corrupt stray_operator 'R body = muscle *' 'R body = muscle * *' "$r:19" "expected a value, found '*'"
corrupt unknown_name 'R body = muscle' 'R body = muscel' "$r:10" "unknown name 'muscel'"
corrupt unbalanced_bracket '* (p(53) - p(61))' '* ((p(53) - p(61))' "$r:52" "unbalanced bracket"
corrupt type_mismatch 'd = damping' 'd = (damping, 0, 0)' "$(line_of 'd = damping'):5" "type mismatch"
corrupt index_outside 'p(53) - p(61)' 'p(53) - p(62)' "$r:63" "index outside the entity"
corrupt division_by_zero 'let gamma = 1 - beta' 'let gamma = 1 / beta' "$(line_of 'let gamma'):17" "a division that can be by zero"

# The good file passes the same check.
cp "$good" "$out/entities/bad.formula"
"$sixmat" check "$out/world.toml" >"$out/good.out" 2>&1 || { fail "the good file: exit $?"; cat "$out/good.out"; }

[ "$failures" -eq 0 ] || { echo "$failures failures"; exit 1; }
echo "all refusals hold"
