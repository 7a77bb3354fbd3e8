"""Shared by the module's tests: where the sources and the sixmat program
are (ctest sets SIXMAT_SOURCE_DIR and SIXMAT_BIN), and running the program."""
import os
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(os.environ.get("SIXMAT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
SIXMAT_BIN = os.environ.get("SIXMAT_BIN", str(ROOT / "build/release/bin/sixmat"))
WORLDS = ROOT / "worlds"
DATA = ROOT / "tests/data"
sys.path.insert(0, str(ROOT / "examples/python"))


def world(name):
    return str(WORLDS / name)


def without_outputs(name, folder):
    """A copy of worlds/<name> in `folder` without its [output] table: the
    same world, with no pictures or videos for the program to make."""
    text = re.sub(r"(?ms)^\[output\].*?(?=^\[|\Z)", "", (WORLDS / name).read_text())
    path = pathlib.Path(folder) / name
    path.write_text(text)
    return str(path)


def run_cli(*args, check=True):
    """Runs the sixmat program; returns the finished process (text)."""
    proc = subprocess.run([SIXMAT_BIN, *map(str, args)], capture_output=True, text=True, cwd=ROOT)
    if check and proc.returncode != 0:
        raise AssertionError(f"sixmat {' '.join(map(str, args))}: exit {proc.returncode}\n{proc.stderr}")
    return proc



def waiting_class():
    """An entity class of one particle whose react waits for the test (its
    `entered` and `proceed` events): the world is mid-step meanwhile. A
    fresh class, with fresh events, each call."""
    import threading

    import numpy as np

    import sixmat

    class Waiting(sixmat.PythonEntity):
        particle_count = 1
        entered, proceed = threading.Event(), threading.Event()

        def initial_state(self):
            return {"p0": [[20.0, 6.0, 20.0]], "d": 0.9}

        def react(self, ctx):
            Waiting.entered.set()
            assert Waiting.proceed.wait(60)
            return np.zeros((1, 3))

    return Waiting
