"""The demo builds only what its run needs: scripts/demo.sh, run in a copy of
the tree whose build.sh and sixmat only record their arguments, asks for
named targets, and make's dry run of those targets from scratch in this built
tree compiles no test and no benchmark, while it compiles the program, the
library and the product's plugins.

usage: demo_build_test.py SOURCE_DIR BUILD_DIR WORK_DIR
"""
import os
import pathlib
import shutil
import subprocess
import sys

source, build, work = (pathlib.Path(a).resolve() for a in sys.argv[1:4])


def fail(message):
    print("FAIL:", message)
    sys.exit(1)


# --- 1. What the demo asks build.sh for -------------------------------------
shutil.rmtree(work, ignore_errors=True)
(work / "scripts").mkdir(parents=True)
(work / "build/release/bin").mkdir(parents=True)
shutil.copy(source / "scripts/demo.sh", work / "scripts/demo.sh")
record = work / "build_args.txt"
(work / "scripts/build.sh").write_text(f'printf "%s\\n" "$@" > "{record}"\n')
program = work / "build/release/bin/sixmat"
program.write_text("#!/bin/sh\nexit 0\n")
program.chmod(0o755)
subprocess.run(["bash", str(work / "scripts/demo.sh")], check=True, cwd=work, timeout=60)
targets = [t for t in record.read_text().split("\n") if t]
if not targets:
    fail("scripts/demo.sh runs scripts/build.sh with no target: it builds the whole tree, tests included")

# --- 2. What those targets build --------------------------------------------
# make's dry run from scratch (-n -B) in this built tree lists every compile
# the targets need, without running one.
dry = subprocess.run(["make", "-C", str(build), "-n", "-B", *targets], capture_output=True, text=True, timeout=120)
if dry.returncode != 0:
    fail(f"make -n -B {' '.join(targets)} failed:\n{dry.stderr[-2000:]}")
compiled = set()
for line in dry.stdout.splitlines():
    words = line.split()
    for k, w in enumerate(words[:-1]):
        if w == "-c" and words[k + 1].endswith((".cc", ".cpp", ".c")):
            path = words[k + 1]
            compiled.add(os.path.relpath(path, source) if os.path.isabs(path) else path)
if not compiled:
    fail("the dry run compiles nothing: is this the Unix Makefiles generator's tree?")
strays = sorted(p for p in compiled if p.startswith(("tests/", "bench/", "fuzz/")))
if strays:
    fail(f"the demo's build compiles {len(strays)} test or benchmark files, such as {strays[:5]}")
for need in ["apps/sixmat/main.cc", "plugins/terrain/", "plugins/inchworm/", "plugins/roller/", "api/"]:
    if not any(p.startswith(need) for p in compiled):
        fail(f"the demo's build does not compile {need}")
print(f"ok: the demo builds {' '.join(targets)}: {len(compiled)} files, no test or benchmark")
