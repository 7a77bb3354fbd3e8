#!/usr/bin/env bash
# `sixmat new-plugin NAME` over awkward names: each name it accepts gives a
# folder whose world names its entities apart and whose plugin and test
# sources compile (each folder's files wrapped in a namespace of its own, all
# in two translation units, so that the whole list costs two compilations);
# each name it does not accept is refused plainly, exit 2. The real build and
# ctest of such a folder is install_test.sh's.
#   new_plugin_names_test.sh SIXMAT CXX WORK INCLUDE_DIR...
set -u
sixmat=$1 cxx=$2 work=$3
shift 3
includes=()
for dir in "$@"; do includes+=(-I "$dir"); done
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work" && mkdir -p "$work"

# Names of the template's own identifiers, of the SDK's types, C++ keywords,
# a macro of the build (NDEBUG), and the entity the world places beside it.
accepted=(worm params const_columns mutable_columns param_type entity class int template namespace
          n_d_e_b_u_g k a_b x1 my__worm worm_ sixmat testing gtest test all)
refused=(2worm _worm Worm my-worm "" inchworm roller terrain
         a2345678901234567890123456789012345678901234567890123456789012345)

for name in "${refused[@]}"; do
  out=$("$sixmat" new-plugin "$name" "$work/refused_$RANDOM" 2>&1)
  code=$?
  [ $code -eq 2 ] || fail "new-plugin '$name': exit $code, not 2: $out"
  case "$out" in *"sixmat: error: "*) ;; *) fail "new-plugin '$name' was not refused plainly: $out" ;; esac
done

plugins="$work/plugins.cc" tests="$work/tests.cc"
{
  echo '#include <sixmat/plugin_api.h>'
  echo '#include <cmath>'
  echo '#include <exception>'
  echo '#include <string>'
  echo '#undef SIXMAT_EXPORT_PLUGIN'
  echo '#define SIXMAT_EXPORT_PLUGIN(descriptor) static_assert(sizeof(descriptor) > 0);'
} > "$plugins"
{
  echo '#include <gtest/gtest.h>'
  echo '#include <sixmat/testing.h>'
  echo '#include <cmath>'
  echo '#include <string>'
  echo '#define PLUGIN_DIR "plugins"'
  echo '#define WORLD_FILE "world.toml"'
} > "$tests"
k=0
for name in "${accepted[@]}"; do
  dir="$work/$name"
  "$sixmat" new-plugin "$name" "$dir" > "$work/$name.log" 2>&1 || { cat "$work/$name.log"; fail "new-plugin '$name' refused"; }
  for f in CMakeLists.txt README.md "$name.cc" "$name"_test.cc "$name.toml"; do
    [ -s "$dir/$f" ] || fail "new-plugin '$name' wrote no $f"
  done
  twice=$(grep -E '^name = ' "$dir/$name.toml" | sort | uniq -d)
  [ -z "$twice" ] || fail "new-plugin '$name': its world names two entities alike: $twice"
  k=$((k + 1))
  printf 'namespace probe_%d {\n#include "%s"\n}\n' $k "$dir/$name.cc" >> "$plugins"
  printf 'namespace probe_%d {\n#include "%s"\n}\n' $k "$dir/${name}_test.cc" >> "$tests"
done
for tu in "$plugins" "$tests"; do
  "$cxx" -std=c++20 -fsyntax-only -DNDEBUG -Wall -Wextra -Werror "${includes[@]}" "$tu" > "$tu.log" 2>&1 ||
    { head -c 6000 "$tu.log"; fail "the folders of the names above do not compile ($tu)"; }
done
echo "new_plugin_names_test.sh: ${#accepted[@]} names accepted, each folder's sources compile; ${#refused[@]} refused"
