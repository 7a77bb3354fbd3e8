#!/usr/bin/python3
"""The metrics CSV in both layouts, and the units sidecars of metrics and sweep tables.

Runs tests/data/good_trajectory.toml (two Inchworms on the flat road) with
the wide metrics and with metrics_layout = "long", then checks that:

- the long table is step,time,entity,name,value and holds exactly the wide
  table's values, cell for cell (progress_unit, a label, left out);
- each has a JSON sidecar <file>.json naming its columns with their units,
  the layout, the sixmat version, the world and its FNV-1a hash, the time step;
- `sixmat check` refuses a long layout with plots, and an unknown layout;
- a sweep's table (tests/sweep/data/grid.toml) has the same kind of sidecar.

usage: metrics_layout_test.py SIXMAT DATA SWEEP_DATA OUTDIR
"""
import csv
import json
import os
import re
import subprocess
import sys

from check_list import check, finish, fresh_folder

sixmat, data, sweep_data, out = sys.argv[1:5]
fresh_folder(out)


world = os.path.join(data, "good_trajectory.toml")


def run(folder, *extra):
    subprocess.run([sixmat, "run", world, "--out", os.path.join(out, folder), "--quiet",
                    "--set", "output.trajectory=", "--set", "output.metrics=m.csv", *extra], check=True)
    path = os.path.join(out, folder, "m.csv")
    with open(path) as f:
        rows = list(csv.reader(f))
    with open(path + ".json") as f:
        side = json.load(f)
    return rows, side


wide, wide_side = run("wide")
long_rows, long_side = run("long", "--set", "output.metrics_layout=long")
header = wide[0]
check(long_rows[0] == ["step", "time", "entity", "name", "value"], "the long header: %s" % long_rows[0])
expected = []
for r in wide[1:]:
    for name, value in zip(header[3:], r[3:]):
        if value != "" and name != "progress_unit":
            expected.append([r[0], r[1], r[2], name, value])
print("wide: %d rows of %d columns; long: %d rows" % (len(wide) - 1, len(header), len(long_rows) - 1))
check(long_rows[1:] == expected, "the long rows hold the wide table's values, in its order")
check(len({r[3] for r in long_rows[1:]}) > 5, "several quantities per entity")

for side, layout in ((wide_side, "wide"), (long_side, "long")):
    check(side["table"] == "m.csv" and side["layout"] == layout, "%s sidecar names its table" % layout)
    check(re.fullmatch(r"[0-9a-f]{16}", side["world_fnv1a"]) is not None, "the world's hash")
    check(side["time_step"] == 0.01, "the time step")
    check(side["world_file"].endswith("good_trajectory.toml"), "the world file")
    check(re.match(r"\d+\.\d+", side["sixmat_version"]) is not None, "the sixmat version")
units = {c["name"]: c["unit"] for c in wide_side["columns"]}
check([c["name"] for c in wide_side["columns"]] == header, "the wide sidecar lists the header's columns")
check(units["step"] == "steps" and units["time"] == "model time unit" and units["cx"] == "particle radius",
      "units of step, time, cx: %s" % units)
long_names = [c["name"] for c in long_side["columns"]]
check(long_names[:5] == ["step", "time", "entity", "name", "value"] and long_names[5:] == header,
      "the long sidecar lists its columns, then the quantities")

for extra, why in ((["--set", "output.metrics=m.csv", "--set", "output.plots=p",
                     "--set", "output.metrics_layout=long"], "plots"),
                   (["--set", "output.metrics=m.csv", "--set", "output.metrics_layout=tall"], "unknown")):
    bad = subprocess.run([sixmat, "check", world, *extra], capture_output=True, text=True)
    check(bad.returncode == 2 and "metrics_layout" in bad.stderr, "%s refused: %s" % (why, bad.stderr.strip()))

# A sweep's table.
subprocess.run([sixmat, "sweep", os.path.join(sweep_data, "grid.toml"), "--out", os.path.join(out, "sweep"),
                "--quiet"], check=True)
with open(os.path.join(out, "sweep", "grid.csv")) as f:
    sweep_header = next(csv.reader(f))
with open(os.path.join(out, "sweep", "grid.csv.json")) as f:
    side = json.load(f)
check([c["name"] for c in side["columns"]] == sweep_header, "the sweep sidecar lists the table's columns")
check(side["world_file"].endswith("roller.toml") and re.fullmatch(r"[0-9a-f]{16}", side["world_fnv1a"]),
      "the sweep's base world and its hash")
check({c["name"]: c["unit"] for c in side["columns"]}["end_step"] == "steps", "end_step in steps")
check(side["time_step"] > 0, "the sweep world's time step")

finish()
