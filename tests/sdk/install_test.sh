#!/usr/bin/env bash
# The installed SDK used from outside, under two prefixes in turn (each a
# fresh `cmake --install` of this build tree, outside it):
#   - the package sets SIXMAT_PLUGIN_INSTALL_DIR and SIXMAT_EXECUTABLE to the prefix's own;
#   - the installed sixmat searches its prefix's plugin folder, never the build tree;
#   - share/sixmat/worlds and share/doc/sixmat are there, and a world of them runs;
#   - the bash completion is in share/bash-completion/completions/sixmat and completes;
#   - `sixmat new-plugin` writes a plugin (wiggler, then worm) that builds against the prefix and
#     passes its tests (its GoogleTest, `sixmat conform`, its world) as written,
#     then installs into the prefix's plugin folder, where sixmat finds it;
#   - docs/examples/drifter builds and passes its tests (the first prefix);
#   - docs/examples/app builds against libsixmat (sixmat::sixmat) and runs a world.
# usage: install_test.sh BUILD_DIR SOURCE_DIR WORK_DIR CXX CXXFLAGS LDFLAGS
set -euo pipefail
build=$1 src=$2 work=$3 cxx=$4 cxxflags=$5 ldflags=$6
rm -rf "$work"
mkdir -p "$work"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sixmat_install_XXXXXX")
trap 'rm -rf "$tmp"' EXIT
tmp=$(cd "$tmp" && pwd -P)  # as the programs see it, links resolved
jobs=$(nproc)

fail() { echo "install_test.sh: FAIL: $*" >&2; exit 1; }
# The flags of this build (the sanitizers' among them) for the outside builds.
configure() {
  cmake -S "$1" -B "$2" -DCMAKE_PREFIX_PATH="$3" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" \
    -DCMAKE_CXX_FLAGS="$cxxflags" -DCMAKE_EXE_LINKER_FLAGS="$ldflags" -DCMAKE_SHARED_LINKER_FLAGS="$ldflags" \
    -DCMAKE_MODULE_LINKER_FLAGS="$ldflags" > "$2.configure.log" 2>&1 || { cat "$2.configure.log"; fail "configure $1"; }
}

n=0
for prefix in "$tmp/prefix_one/sixmat" "$tmp/another"; do
  n=$((n + 1))
  echo "== prefix $n: $prefix"
  cmake --install "$build" --prefix "$prefix" > "$work/install_$n.log" || { cat "$work/install_$n.log"; fail "install"; }
  plugins="$prefix/lib/sixmat/plugins"
  docs=share/doc/sixmat
  for f in bin/sixmat include/sixmat/plugin_api.h include/sixmat/testing.h include/sixmat/testing/dense_twin.h \
           include/sixmat/components.h lib/cmake/sixmat/sixmatConfig.cmake lib/cmake/sixmat/SixmatPluginTests.cmake lib/cmake/sixmat/SixmatPluginLink.cmake \
           lib/libsixmat_testing.a lib/libsixmat_dense_twin.a share/sixmat/worlds/inchworm_flat.toml \
           "${docs}/writing_a_plugin.md" "${docs}/examples/app/main.cc" share/bash-completion/completions/sixmat; do
    [ -e "$prefix/$f" ] || fail "$prefix/$f was not installed"
  done
  # shellcheck disable=SC2016
  bash -c 'source "$1"; COMP_WORDS=(sixmat run --st); COMP_CWORD=2; _sixmat; [ "${COMPREPLY[*]}" = --steps ]' _ \
    "$prefix/share/bash-completion/completions/sixmat" || fail "the installed completion does not complete"
  ls "$prefix"/lib/libsixmat.so* > /dev/null || fail "libsixmat.so was not installed"
  for p in inchworm roller terrain; do [ -f "$plugins/libsixmat_$p.so" ] || fail "plugin $p not in $plugins"; done

  # The package's variables, as an outside project sees them.
  mkdir -p "$work/probe_$n"
  cat > "$work/probe_$n/CMakeLists.txt" <<'PROBE'
cmake_minimum_required(VERSION 3.25)
project(probe LANGUAGES CXX)
find_package(sixmat REQUIRED)
message(STATUS "plugin dir: ${SIXMAT_PLUGIN_INSTALL_DIR}")
message(STATUS "executable: ${SIXMAT_EXECUTABLE}")
message(STATUS "data dir: ${SIXMAT_DATA_DIR}")
PROBE
  configure "$work/probe_$n" "$work/probe_$n/build" "$prefix"
  real=$prefix
  grep -qx -- "-- plugin dir: $real/lib/sixmat/plugins" "$work/probe_$n/build.configure.log" ||
    { cat "$work/probe_$n/build.configure.log"; fail "SIXMAT_PLUGIN_INSTALL_DIR is not $real/lib/sixmat/plugins"; }
  grep -qx -- "-- executable: $real/bin/sixmat" "$work/probe_$n/build.configure.log" || fail "SIXMAT_EXECUTABLE"
  grep -qx -- "-- data dir: $real/share/sixmat" "$work/probe_$n/build.configure.log" || fail "SIXMAT_DATA_DIR"

  # The installed program: its prefix's plugins, not the build tree's.
  "$prefix/bin/sixmat" plugins > "$work/plugins_$n.txt"
  grep -q "^  $plugins\$" "$work/plugins_$n.txt" || { cat "$work/plugins_$n.txt"; fail "$plugins is not searched"; }
  if grep -q "$build" "$work/plugins_$n.txt"; then cat "$work/plugins_$n.txt"; fail "the installed sixmat searches the build tree"; fi
  grep -q "^inchworm .* $plugins/libsixmat_inchworm.so\$" "$work/plugins_$n.txt" || fail "inchworm not loaded from $plugins"
  "$prefix/bin/sixmat" run "$prefix/share/sixmat/worlds/inchworm_flat.toml" --steps 50 --quiet --out "$work/run_$n" ||
    fail "the installed world did not run"

  # A new plugin, built and tested against this prefix as written; the second
  # is named "worm", a name its world's Inchworm must not share.
  new=wiggler
  [ $n = 2 ] && new=worm
  "$prefix/bin/sixmat" new-plugin $new "$work/${new}_$n" > /dev/null
  configure "$work/${new}_$n" "$work/${new}_$n/build" "$prefix"
  cmake --build "$work/${new}_$n/build" -j "$jobs" > "$work/${new}_$n/build.log" 2>&1 ||
    { cat "$work/${new}_$n/build.log"; fail "the new plugin did not build"; }
  ctest --test-dir "$work/${new}_$n/build" --output-on-failure -j "$jobs" > "$work/${new}_$n/ctest.log" 2>&1 ||
    { cat "$work/${new}_$n/ctest.log"; fail "the new plugin's tests failed"; }
  grep -q "$new.conform .*Passed" "$work/${new}_$n/ctest.log" || { cat "$work/${new}_$n/ctest.log"; fail "no conform test"; }
  grep -q "100% tests passed" "$work/${new}_$n/ctest.log" || fail "not every test of the new plugin passed"
  tail -n 3 "$work/${new}_$n/ctest.log"
  cmake --install "$work/${new}_$n/build" > /dev/null
  [ -f "$plugins/libsixmat_$new.so" ] || fail "the new plugin was not installed into $plugins"
  "$prefix/bin/sixmat" plugins | grep -q "^$new 0.1.0 (entity plugin" || fail "the installed sixmat does not find $new"
  "$prefix/bin/sixmat" run "$work/${new}_$n/$new.toml" --steps 50 --quiet --out "$work/run_$n" ||
    fail "the new plugin's world did not run from the prefix"

  # The hand-written example of the documents, with its conform test.
  if [ $n = 1 ]; then
    configure "$src/docs/examples/drifter" "$work/drifter" "$prefix"
    cmake --build "$work/drifter" > "$work/drifter.build.log" 2>&1 || { cat "$work/drifter.build.log"; fail "the drifter did not build"; }
    ctest --test-dir "$work/drifter" --output-on-failure > "$work/drifter.ctest.log" 2>&1 ||
      { cat "$work/drifter.ctest.log"; fail "the drifter's tests failed"; }
    grep -q "drifter.conform .*Passed" "$work/drifter.ctest.log" || fail "the drifter has no conform test"
  fi

  # A program of its own over libsixmat.
  configure "$src/docs/examples/app" "$work/app_$n" "$prefix"
  cmake --build "$work/app_$n" > "$work/app_$n.build.log" 2>&1 || { cat "$work/app_$n.build.log"; fail "the example app did not build"; }
  "$work/app_$n/sixmat_app" "$prefix/share/sixmat/worlds/two_inchworms.toml" 200 > "$work/app_$n.txt" ||
    { cat "$work/app_$n.txt"; fail "the example app failed"; }
  grep -q "^step 200 (t = 2):" "$work/app_$n.txt" || { cat "$work/app_$n.txt"; fail "the example app did not step"; }
  cat "$work/app_$n.txt"
done
echo "install_test.sh: both prefixes good"
