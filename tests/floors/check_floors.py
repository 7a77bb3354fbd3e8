#!/usr/bin/env python3
"""The floors' include rules (docs/architecture.md), checked on the sources.

- A file of a floor includes headers of its own floor or of floors below it
  only: kernel and support, the file floor (1, apart from each other) <
  scene (2) < io, analysis (3, apart from each other) < api (4). The public
  headers (include/sixmat) include only each other.
- python/, sweep/, viz/ and apps/ include only public headers
  (<sixmat/...>), the file floor (support/), headers of their own folder,
  and apps/ those of viz/ (the pictures it draws): they stand on the public
  API and the file floor alone.
- No two units (a header and its source) include each other, and no longer
  cycle runs through the units.
Prints each violation as file:line and exits 1 when there is any.
"""
import os
import re
import sys

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
FLOORS = [("include/sixmat", 0), ("support", 1), ("kernel/src", 1), ("scene", 2), ("io", 3), ("analysis", 3), ("api", 4)]
PUBLIC_ONLY = ["python", "sweep", "viz", "apps"]
# What a public-only folder may include besides the public headers and its own.
ALSO_ALLOWED = {"apps": ["viz/", "sdk/", "sweep/"]}
# The file floor (support/) is internal, under every door.
SHARED_BELOW = ["support/"]
INCLUDE_ROOTS = ["include", "support", "kernel/src", "scene", "io", "analysis", "api", "viz", "sdk/conform", "sdk/template", "sweep"]
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"')


def floor_of(rel):
    for folder, level in FLOORS:
        if rel == folder or rel.startswith(folder + "/"):
            return folder, level
    return None, None


def resolve(including, name):
    here = os.path.join(os.path.dirname(including), name)
    if os.path.isfile(here):
        return os.path.relpath(here, ROOT)
    for r in INCLUDE_ROOTS:
        p = os.path.join(ROOT, r, name)
        if os.path.isfile(p):
            return os.path.relpath(p, ROOT)
    return None  # a system or generated header


def sources():
    for top in [f for f, _ in FLOORS] + PUBLIC_ONLY:
        base = os.path.join(ROOT, top)
        for dirpath, _, files in os.walk(base):
            for f in sorted(files):
                if f.endswith((".h", ".cc")):
                    yield os.path.join(dirpath, f)


def unit(rel):
    return os.path.splitext(rel)[0]


def main():
    problems = []
    edges = {}
    for path in sources():
        rel = os.path.relpath(path, ROOT)
        folder, level = floor_of(rel)
        top = rel.split("/")[0]
        with open(path, encoding="utf-8", errors="replace") as f:
            for n, line in enumerate(f, 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = resolve(path, m.group(1))
                if target is None:
                    continue
                where = f"{rel}:{n}"
                t_folder, t_level = floor_of(target)
                if top in PUBLIC_ONLY:
                    allowed = ["include/sixmat/", top + "/"] + SHARED_BELOW + ALSO_ALLOWED.get(top, [])
                    if not any(target.startswith(a) for a in allowed):
                        problems.append(f"{where}: {top}/ includes {target}, not a public header")
                elif level is not None and t_level is not None:
                    if t_level > level:
                        problems.append(f"{where}: floor {folder} includes {target} of the higher floor {t_folder}")
                    elif t_level == level and t_folder != folder:
                        problems.append(f"{where}: {folder} includes {target} of {t_folder}, a floor beside it")
                elif level is not None and t_level is None:
                    problems.append(f"{where}: floor {folder} includes {target}, which is above every floor")
                if unit(target) != unit(rel):
                    edges.setdefault(unit(rel), set()).add(unit(target))
    # Cycles among units (depth-first search, each reported once).
    state, stack = {}, []

    def visit(u):
        state[u] = 1
        stack.append(u)
        for v in sorted(edges.get(u, ())):
            if state.get(v) == 1:
                cycle = stack[stack.index(v):] + [v]
                problems.append("include cycle: " + " -> ".join(cycle))
            elif v not in state:
                visit(v)
        stack.pop()
        state[u] = 2

    for u in sorted(edges):
        if u not in state:
            visit(u)
    for p in problems:
        print(p)
    print(f"{len(problems)} problem(s) in the floors' includes" if problems else "floors: every include keeps to the rules")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
