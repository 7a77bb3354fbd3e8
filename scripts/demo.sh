#!/usr/bin/env bash
# From a fresh Debian 12 machine to a finished demo run: install, build, run
# Inchworm on Rough Road (docs/model.md section 5): the summary, the picture, the
# trajectory, metrics and plots, and an MP4 of the run in out/. It builds
# only the program, the library and the plugins (the `sixmat` target):
# scripts/test.sh builds the tests and benchmarks.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh sixmat
mkdir -p out
./build/release/bin/sixmat run worlds/inchworm_rough_road.toml --out out "$@"
if [ -f out/inchworm_rough_road.html ]; then
  echo "3D viewer: open out/inchworm_rough_road.html in a browser (press ? there for its keys)"
fi
