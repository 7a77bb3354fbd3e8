#!/usr/bin/python3
"""ASE and OVITO read sixmat's extended XYZ trajectories right.

Runs `sixmat run` on tests/data/good_trajectory.toml (and its variant with
the terrain in every frame), then reads the trajectory with ASE's own
extxyz reader (Debian's python3-ase 3.22: ase.io.read(..., index=":")):

- every frame holds the same particles: the 124 moving ones (the terrain in
  worms_terrain.xyz, written once, ids 124 .. 3723), or all 3724 with
  terrain_every_frame;
- atoms.get_velocities() returns the velocities: ASE 3.22 maps no column
  name to velocities; get_velocities() is get_momenta() / get_masses(), and
  the file has `momenta` (the velocities) with unit `masses`. Checked
  against the final state sixmat dumps (--dump-state, %.17g) to the bit:
  the file's numbers are the shortest that read back to the same double.
  The same numbers are in `velo`, OVITO's name for velocities;
- the species are chemical symbols, one per part (ASE's symbols differ by
  part), with the integer part_id beside them; the `id` column is the
  global index, `radius` is 1.0 (half the contact range 2), `part` names
  the part, `entity` the [[entity]] and `entity_id` its index;
- the header's names map in OVITO's extended XYZ importer as the table
  below says (OVITO_MAPPED), and no two columns map to the same OVITO
  property (OVITO refuses such a file).

usage: ase_read_test.py SIXMAT DATA OUTDIR
"""
import csv
import os
import subprocess
import sys

import numpy as np

from check_list import check, finish, fresh_folder

try:
    import ase.io
except ImportError:
    print("ASE (python3-ase) is not installed: run this with Debian's /usr/bin/python3")
    sys.exit(1)

# How OVITO's XYZ importer maps extended XYZ column names (lower-cased) to
# its particle properties: XYZImporter::mapVariableToProperty in
# src/ovito/particles/import/xyz/XYZImporter.cpp of OVITO 3.0 (the copy of
# its source in the GitHub repository GroupProject2020/Ovito), the names
# sixmat writes and their neighbours. Names not in it become user properties
# when they are R or I columns; OVITO skips other S columns ("unsupported
# data type"). OVITO 3's InputColumnMapping::validate() (InputColumnMapping.cpp)
# refuses two columns mapped to one property ("cannot both be mapped"),
# which is why the integer part column is part_id, not `type`: `type`,
# `element`, `atom_types` and `species` all map to Particle Type.
OVITO_MAPPED = {
    "type": "Particle Type", "element": "Particle Type", "atom_types": "Particle Type",
    "species": "Particle Type", "pos": "Position", "velo": "Velocity",
    "velo_mag": "Velocity Magnitude", "radius": "Radius", "id": "Particle Identifier",
    "mass": "Mass", "charge": "Charge", "color": "Color", "selection": "Selection",
    "force": "Force", "forces": "Force", "molecule": "Molecule Identifier",
    "molecule_type": "Molecule Type", "omega": "Angular Velocity",
}
# What each sixmat column must become in OVITO (a user property: OVITO's own
# name is the column's).
SIXMAT_IN_OVITO = {
    "species": "Particle Type", "pos": "Position", "velo": "Velocity", "id": "Particle Identifier",
    "radius": "Radius", "momenta": "user", "masses": "user", "part_id": "user",
    "entity_id": "user", "local": "user", "part": "skipped", "entity": "skipped",
}


def ovito_reading(properties):
    """{column: OVITO property, 'user' or 'skipped'} as OVITO's importer maps `properties`."""
    fields = properties.split(":")
    out = {}
    for k in range(0, len(fields), 3):
        name, kind = fields[k], fields[k + 1]
        mapped = OVITO_MAPPED.get(name.lower())
        out[name] = mapped if mapped else ("user" if kind in ("R", "I") else "skipped")
    return out


sixmat, data, out = sys.argv[1:4]
fresh_folder(out)


def run(world, folder):
    dump = os.path.join(out, folder + ".csv")
    subprocess.run([sixmat, "run", os.path.join(data, world), "--out", os.path.join(out, folder),
                    "--quiet", "--dump-state", dump], check=True)
    with open(dump) as f:
        rows = list(csv.DictReader(f))
    return np.array([[float(r[k]) for k in ("vx", "vy", "vz")] for r in rows])


# Terrain in its own file (the default).
final_v = run("good_trajectory.toml", "apart")
frames = ase.io.read(os.path.join(out, "apart", "worms.xyz"), index=":")
print("worms.xyz: %d frames of %s particles" % (len(frames), sorted({len(a) for a in frames})))
check(len(frames) == 7, "7 frames (steps 0, 50, ..., 300), not %d" % len(frames))
check(all(len(a) == 124 for a in frames), "every frame has the 124 moving particles")
last = frames[-1]
v = last.get_velocities()
scale = np.maximum(1.0, np.abs(final_v))
err = np.max(np.abs(v - final_v) / scale)
print("get_velocities() of the last frame against --dump-state: max relative difference %.3g, |v| up to %.3g"
      % (err, np.max(np.abs(v))))
check(np.max(np.abs(v)) > 1e-3, "the velocities are not all zero")
check(np.array_equal(v, final_v), "get_velocities() returns the state's velocities to the bit")
check(np.all(frames[0].get_velocities() == 0), "step 0: the worms are at rest")
check(list(last.arrays["id"]) == list(range(124)), "id is the global index")
check(np.all(last.arrays["radius"] == 1.0), "radius 1")
check(set(last.arrays["entity"]) == {"worm_a", "worm_b"}, "entity names")
check("inchworm_leg" in set(last.arrays["part"]), "part names")
check(last.info.get("step") == 300, "step=300 in the comment line")
check(abs(last.info.get("time") - 3.0) < 1e-12, "time=3 in the comment line")
check(np.array_equal(last.arrays["velo"], v), "velo holds the velocities get_velocities() returns")
symbols = last.get_chemical_symbols()
parts = last.arrays["part"]
by_part = {}
for sym, part, pid in zip(symbols, parts, last.arrays["part_id"]):
    by_part.setdefault(part, set()).add((sym, int(pid)))
print("parts as ASE reads them: %s" % sorted((p, sorted(s)) for p, s in by_part.items()))
check(len(by_part) >= 2, "the inchworm has several parts")
check(all(len(s) == 1 for s in by_part.values()), "one species symbol and part_id per part")
check(len({next(iter(s)) for s in by_part.values()}) == len(by_part), "the parts' symbols differ")
check(list(last.arrays["entity_id"]) == [0] * 62 + [1] * 62, "entity_id is the entity's index")
with open(os.path.join(out, "apart", "worms.xyz")) as f:
    f.readline()
    header = f.readline()
properties = dict(kv.split("=", 1) for kv in header.split() if kv.startswith("Properties="))["Properties"]
reading = ovito_reading(properties)
print("OVITO reads the columns as: %s" % reading)
check(reading == SIXMAT_IN_OVITO, "OVITO maps the columns as docs/pictures.md says: %s" % reading)
mapped = [p for p in reading.values() if p not in ("user", "skipped")]
check(len(mapped) == len(set(mapped)), "no two columns map to the same OVITO property")
check(last.info.get("terrain_file") == "worms_terrain.xyz", "terrain_file names the terrain")
terrain = ase.io.read(os.path.join(out, "apart", "worms_terrain.xyz"))
print("worms_terrain.xyz: %d particles, ids %d .. %d" % (len(terrain), terrain.arrays["id"][0],
                                                         terrain.arrays["id"][-1]))
check(len(terrain) == 3600, "the terrain file has the 60 x 60 flat road")
check(list(terrain.arrays["id"]) == list(range(124, 3724)), "terrain ids follow the moving ones")
check(set(terrain.arrays["part"]) == {"terrain"}, "terrain part")
check(set(terrain.arrays["entity_id"]) == {-1}, "terrain entity_id -1")
check(len(set(terrain.get_chemical_symbols()) & set(symbols)) == 0, "the terrain's species is its own")

# The terrain in every frame.
run("good_trajectory_terrain_every_frame.toml", "every")
frames = ase.io.read(os.path.join(out, "every", "worms.xyz"), index=":")
print("worms.xyz with terrain_every_frame: %d frames of %s particles"
      % (len(frames), sorted({len(a) for a in frames})))
check(all(len(a) == 3724 for a in frames), "every frame has all 3724 particles")
check(not os.path.exists(os.path.join(out, "every", "worms_terrain.xyz")), "no terrain file then")
check(np.array_equal(frames[-1].get_velocities()[:124], final_v),
      "get_velocities() with the terrain in every frame")

finish()
