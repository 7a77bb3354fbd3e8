"""A trajectory written by `sixmat run`, read with ASE, next to the live state
of the same world stepped from Python: frame by frame the positions agree to
the bit (extended XYZ keeps the digits that read back to the same double,
docs/pictures.md).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/ase_trajectory.py [--out DIR]
"""
import argparse
import os
import pathlib
import subprocess
import tempfile

import ase.io
import numpy as np

import sixmat

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=pathlib.Path, default=None, help="folder for the run's files (default: a temporary one)")
    ap.add_argument("--world", default=str(ROOT / "worlds/inchworm_flat.toml"))
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--sixmat", default=os.environ.get("SIXMAT_BIN", str(ROOT / "build/release/bin/sixmat")))
    args = ap.parse_args()
    out = args.out or pathlib.Path(tempfile.mkdtemp(prefix="sixmat_ase_"))
    out.mkdir(parents=True, exist_ok=True)

    # The program writes the trajectory the world file asks for ([output] trajectory, every).
    subprocess.run([args.sixmat, "run", args.world, "--steps", str(args.steps), "--out", str(out), "--quiet"],
                   check=True)
    w = sixmat.World.load(args.world)
    name = [line.split('"')[1] for line in w.text.splitlines() if line.startswith("trajectory")][0]
    frames = ase.io.read(out / name, index=":")
    print(f"{out / name}: {len(frames)} frames of {', '.join(sorted(set(frames[0].arrays['part'])))}")

    # Unit masses: the file's momenta are the velocities.
    worst = 0.0
    for atoms in frames:
        step = atoms.info["step"]
        w.step(step - w.step_count)
        n = w.moving  # the first frame holds the terrain too; the others the moving particles
        gap = max(np.abs(atoms.positions[:n] - w.p[:n]).max(), np.abs(atoms.get_momenta()[:n] - w.v[:n]).max())
        scale = max(1.0, np.abs(w.p[:n]).max(), np.abs(w.v[:n]).max())
        worst = max(worst, gap / scale)
        centre = atoms.positions[:n].mean(axis=0)
        print(f"step {step:5d}: centroid {centre.round(3)} (file) {w.p[:n].mean(axis=0).round(3)} (live),"
              f" largest difference {gap:.2e}")
    assert worst < 1e-9, f"the file and the live state differ by {worst:.3g} relative"
    print(f"every frame agrees with the live state to {worst:.1e} relative")


if __name__ == "__main__":
    main()
