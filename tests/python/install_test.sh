#!/usr/bin/env bash
# cmake --install puts the Python package into the prefix's site folder, where
# it imports with libsixmat and the plugins of that prefix (docs/python.md section 1),
# with its type stubs and py.typed beside it; the installed program's
# --python-path names that folder.
#   install_test.sh CMAKE BUILD_DIR PYTHON SITE_DIR SOURCE_DIR
set -euo pipefail
cmake=$1 build=$2 python=$3 site=$4 src=$5
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
"$cmake" --install "$build" --prefix "$prefix" > /dev/null
cd "$prefix"
for f in __init__.py _core.pyi py.typed; do
  [ -f "$prefix/$site/sixmat/$f" ] || { echo "FAIL: $site/sixmat/$f is not installed"; exit 1; }
done
said=$("$prefix/bin/sixmat" --python-path)
[ "$said" = "$prefix/$site" ] || { echo "FAIL: sixmat --python-path says '$said', not '$prefix/$site'"; exit 1; }
env -u SIXMAT_PLUGIN_PATH PYTHONPATH="$prefix/$site" "$python" - "$prefix" "$src" <<'PY'
import os, sys
prefix, src = sys.argv[1], sys.argv[2]
import sixmat
assert sixmat.__file__.startswith(prefix), sixmat.__file__
maps = open("/proc/self/maps").read()
libs = {line.split()[-1] for line in maps.splitlines() if "libsixmat.so" in line}
assert libs and all(l.startswith(prefix) for l in libs), libs
found = {p["name"]: p["file"] for p in sixmat.plugins()}
assert all(found[n].startswith(prefix) for n in ("inchworm", "roller", "terrain")), found
w = sixmat.World.load(os.path.join(src, "worlds/inchworm_flat.toml"))
w.step(100)
print(f"installed module: {sixmat.__file__}, libsixmat {sorted(libs)[0]}, {w}")
PY
