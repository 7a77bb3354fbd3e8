#!/usr/bin/env bash
# A plugin that uses a symbol nobody defines fails to build under
# sixmat_add_plugin's link options, naming the symbol (demangled by the
# linker); a load-time "undefined symbol" is left for libraries built without.
#   undefined_symbol_test.sh CMAKE_DIR SOURCE_DIR WORK_DIR CXX
set -u
cmake_dir=$1 src=$2 work=$3 cxx=$4
rm -rf "$work"
cmake -S "$src" -B "$work" -DSIXMAT_CMAKE_DIR="$cmake_dir" -DCMAKE_CXX_COMPILER="$cxx" > "$work.configure.log" 2>&1 ||
  { cat "$work.configure.log"; echo "FAIL: the probe did not configure"; exit 1; }
if cmake --build "$work" > "$work.build.log" 2>&1; then
  cat "$work.build.log"
  echo "FAIL: a plugin with an undefined symbol linked"
  exit 1
fi
grep -q "undefined reference to .probe::missing_piece(double const&)" "$work.build.log" ||
  { cat "$work.build.log"; echo "FAIL: the link failed without naming the symbol"; exit 1; }
echo "undefined_symbol_test.sh: the link refused probe::missing_piece(double const&)"
