#!/usr/bin/python3
"""NetCDF trajectories (trajectory = "<name>.nc") read right, and resume whole.

Runs `sixmat run` on tests/data/good_trajectory.toml with the trajectory set
to worms.nc, then reads it with Debian's python3-netcdf4 and with ASE's
NetCDFTrajectory (ase.io.netcdftrajectory, python3-ase 3.22):

- the AMBER convention's variables: coordinates and velocities (frame,
  atom, spatial), time, cell_lengths / cell_angles (no periodic box),
  integer atom_types (one per part), id, entity_id, the terrain once in
  terrain_coordinates;
- the last frame's positions and velocities equal the --dump-state CSV
  (%.17g) to the bit at float64, and to the float32 rounding with
  trajectory_precision = "float32";
- SIGTERM during a checkpointed run leaves the file whole (every frame the
  header counts is on disk, nothing after it), and the resumed run ends
  with the same file, byte for byte, as a run that went straight there.

usage: netcdf_read_test.py SIXMAT DATA OUTDIR
"""
import csv
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np

from check_list import check, finish, fresh_folder

try:
    import ase.io
    import netCDF4
    from ase.io.netcdftrajectory import NetCDFTrajectory
except ImportError:
    print("python3-netcdf4 and python3-ase are needed: run this with Debian's /usr/bin/python3")
    sys.exit(1)

sixmat, data, out = sys.argv[1:4]
fresh_folder(out)


def dump_of(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    pos = np.array([[float(r[k]) for k in ("x", "y", "z")] for r in rows])
    vel = np.array([[float(r[k]) for k in ("vx", "vy", "vz")] for r in rows])
    return pos, vel


def run(folder, *extra):
    dump = os.path.join(out, folder + ".csv")
    subprocess.run([sixmat, "run", os.path.join(data, "good_trajectory.toml"), "--out",
                    os.path.join(out, folder), "--quiet", "--dump-state", dump,
                    "--set", "output.trajectory=worms.nc", *extra], check=True)
    return dump_of(dump)


# float64: the bits of --dump-state.
pos, vel = run("f64")
path = os.path.join(out, "f64", "worms.nc")
nc = netCDF4.Dataset(path)
print("worms.nc: %s, dimensions %s" % (nc.data_model,
                                       {k: len(d) for k, d in nc.dimensions.items()}))
check(nc.data_model == "NETCDF3_64BIT_OFFSET", "a 64-bit offset NetCDF file")
check(nc.Conventions == "AMBER" and nc.ConventionVersion == "1.0", "the AMBER convention")
check(len(nc.dimensions["frame"]) == 7 and len(nc.dimensions["atom"]) == 124, "7 frames of 124 particles")
c = nc.variables["coordinates"]
v = nc.variables["velocities"]
check(c.dtype == np.float64 and c.units == "angstrom", "float64 coordinates")
check(v.units == "angstrom/picosecond", "velocities' units as the convention names them")
check(np.array_equal(c[-1], pos[:124]), "last frame's coordinates equal --dump-state to the bit")
check(np.array_equal(v[-1], vel[:124]), "last frame's velocities equal --dump-state to the bit")
check(np.all(v[0] == 0), "step 0: at rest")
check(list(nc.variables["step"][:]) == [0, 50, 100, 150, 200, 250, 300], "the frames' steps")
check(np.allclose(nc.variables["time"][:], np.arange(7) * 0.5, rtol=0, atol=1e-12), "the frames' times")
check(np.all(nc.variables["cell_lengths"][:] == 0), "no periodic box: cell lengths 0")
check(np.all(nc.variables["cell_angles"][:] == 90), "cell angles 90")
check(list(nc.variables["id"][-1]) == list(range(124)), "id is the global index")
types = nc.variables["atom_types"][:]
names = [bytes(n).rstrip(b"\0").decode() for n in nc.variables["type_name"][:].filled(b"\0")]
print("types: %s" % {names[t - 1]: int(np.sum(types == t)) for t in sorted(set(types))})
check(len(set(types)) >= 2 and "inchworm_leg" in names, "integer types by part, named in type_name")
check(list(nc.variables["entity_id"][:]) == [0] * 62 + [1] * 62, "entity_id")
t = nc.variables["terrain_coordinates"]
check(t.shape == (3600, 3), "the terrain once, 3600 particles")
# --dump-state has the moving particles only: the terrain against the XYZ
# trajectory's terrain file (%.10g).
subprocess.run([sixmat, "run", os.path.join(data, "good_trajectory.toml"), "--out", os.path.join(out, "xyz"),
                "--quiet", "--steps", "0"], check=True)
road = ase.io.read(os.path.join(out, "xyz", "worms_terrain.xyz"))
check(np.allclose(t[:], road.get_positions(), rtol=1e-9, atol=1e-9), "the terrain's positions")
check(list(nc.variables["terrain_id"][:]) == list(range(124, 3724)), "terrain ids follow the moving ones")
check(set(nc.variables["terrain_types"][:]) == {len(names)}, "the terrain's type is the last")
nc.close()

# ASE: positions to the bit; velocities to the bit with unit masses (ASE
# multiplies them by the masses of the types' elements and divides again).
traj = NetCDFTrajectory(path, "r")
last = traj[-1]
check(len(traj) == 7 and len(last) == 124, "ASE reads 7 frames of 124 atoms")
check(np.array_equal(last.get_positions(), pos[:124]), "ASE positions equal --dump-state to the bit")
check(np.allclose(last.get_velocities(), vel[:124], rtol=1e-15, atol=0), "ASE velocities")
check(len(set(last.get_chemical_symbols())) == len(set(types)), "ASE's symbols differ by part")
traj.close()
unit = NetCDFTrajectory(path, "r", types_to_numbers={int(k): 0 for k in set(types)})
check(np.array_equal(unit[-1].get_velocities(), vel[:124]), "ASE velocities to the bit with unit masses")
unit.close()

# float32.
run("f32", "--set", "output.trajectory_precision=float32")
nc = netCDF4.Dataset(os.path.join(out, "f32", "worms.nc"))
c = nc.variables["coordinates"]
check(c.dtype == np.float32, "trajectory_precision = float32 writes float32")
check(np.array_equal(c[-1], pos[:124].astype(np.float32)), "float32: the rounded positions")
check(np.array_equal(nc.variables["velocities"][-1], vel[:124].astype(np.float32)), "float32: the velocities")
nc.close()
size64 = os.path.getsize(path)
size32 = os.path.getsize(os.path.join(out, "f32", "worms.nc"))
print("file sizes: float64 %d bytes, float32 %d bytes" % (size64, size32))
check(size32 < size64, "float32 is smaller")

bad = subprocess.run([sixmat, "check", os.path.join(data, "good_trajectory.toml"),
                      "--set", "output.trajectory_precision=float32"], capture_output=True, text=True)
check(bad.returncode == 2 and "NetCDF" in bad.stderr, "trajectory_precision refused for XYZ: %s" % bad.stderr)

# SIGTERM during a checkpointed run, then resume; against a straight run.
world = os.path.join(data, "good_interrupt_checkpoint.toml")
nc_set = ["--set", "output.trajectory=worm.nc"]
cut = os.path.join(out, "interrupted")
ckpt = os.path.join(out, "run.ckpt")
p = subprocess.Popen([sixmat, "run", world, "--out", cut, "--quiet", "--checkpoint", ckpt,
                      "--checkpoint-every", "1000", *nc_set], stderr=subprocess.PIPE, text=True)
for _ in range(200):
    if os.path.exists(ckpt) and os.path.getsize(ckpt) > 0:
        break
    time.sleep(0.05)
time.sleep(0.2)
p.send_signal(signal.SIGTERM)
err = p.communicate()[1]
check(p.returncode == 130, "interrupted run exits 130, not %s: %s" % (p.returncode, err))
stopped = int(err.split("interrupted after step ")[1].split(";")[0])
traj_file = os.path.join(cut, "worm.nc")
nc = netCDF4.Dataset(traj_file)
frames = len(nc.dimensions["frame"])
atoms = len(nc.dimensions["atom"])
last_step = int(nc.variables["step"][-1])
nc.close()
cut_size = os.path.getsize(traj_file)
print("interrupted after step %d: %d whole frames, the last at step %d" % (stopped, frames, last_step))
check(last_step == stopped, "the closing frame is the step the run stopped at")
# Copies to resume from later: one with other bytes in a frame (refused),
# one whose header counts another number of frames (the count is the one
# place a NetCDF trajectory changes in place: the resume sets it back).
for name in ("tampered", "recounted"):
    shutil.copytree(cut, os.path.join(out, name))
    shutil.copy(ckpt, os.path.join(out, name + ".ckpt"))
record = 8 + 8 + 2 * 24 * atoms + 24 + 24 + 4 * atoms  # time, step, coordinates, velocities, cell, id
at = cut_size - 3 * record  # a frame before the checkpoint's (the last, a closing frame, is cut anyway)
with open(os.path.join(out, "tampered", "worm.nc"), "r+b") as f:
    f.seek(at)
    byte = f.read(1)
    f.seek(at)
    f.write(bytes([byte[0] ^ 1]))
with open(os.path.join(out, "recounted", "worm.nc"), "r+b") as f:
    f.seek(4)
    f.write((7).to_bytes(4, "big"))
subprocess.run([sixmat, "resume", ckpt, "--more-steps", "55", "--quiet", "--out", cut, "--dump-state",
                os.path.join(out, "resumed.csv")], check=True)
straight = os.path.join(out, "straight")
subprocess.run([sixmat, "run", world, "--out", straight, "--quiet", "--steps", str(stopped + 55),
                "--dump-state", os.path.join(out, "straight.csv"), *nc_set], check=True)
with open(traj_file, "rb") as a, open(os.path.join(straight, "worm.nc"), "rb") as b:
    resumed_bytes, straight_bytes = a.read(), b.read()
check(resumed_bytes == straight_bytes, "the resumed NetCDF trajectory equals the straight run's, byte for byte")
nc = netCDF4.Dataset(os.path.join(straight, "worm.nc"))
straight_frames = len(nc.dimensions["frame"])
nc.close()
bad = subprocess.run([sixmat, "resume", os.path.join(out, "tampered.ckpt"), "--more-steps", "55", "--quiet",
                      "--out", os.path.join(out, "tampered")], capture_output=True, text=True)
check(bad.returncode == 2 and "its contents differ" in bad.stderr,
      "a trajectory with other bytes is refused: %s" % bad.stderr.strip())
subprocess.run([sixmat, "resume", os.path.join(out, "recounted.ckpt"), "--more-steps", "55", "--quiet",
                "--out", os.path.join(out, "recounted")], check=True)
with open(os.path.join(out, "recounted", "worm.nc"), "rb") as f:
    check(f.read() == straight_bytes, "a recounted header is set back: the file equals the straight run's")
# Both files are the same header and whole records: what is left after the
# records the header counts is the header, equal in both.
header = len(straight_bytes) - straight_frames * record
nc = netCDF4.Dataset(os.path.join(straight, "worm.nc"))
check(int(nc.variables["step"][-1]) == stopped + 55, "the straight run's last frame")
nc.close()
check(header > 0 and cut_size - frames * record == header,
      "the interrupted file is its header and %d whole records (%d bytes)" % (frames, cut_size))
print("resumed to step %d: %d frames, the file identical to a straight run's" % (stopped + 55, straight_frames))

finish()
