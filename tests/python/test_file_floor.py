"""The module on the file floor of every door: overrides with an empty key,
thread counts outside 0..256 and a thread count changed while another thread
steps are refused (not a crash, not clamped), and a checkpoint or a
trajectory never replaces a FIFO or a link with a regular file, nor blocks on
a FIFO."""
import os
import threading

import numpy as np
import pytest

import sixmat
from conftest import waiting_class, world


def test_an_empty_override_key_is_refused():
    with pytest.raises(sixmat.WorldError, match="the key is empty"):
        sixmat.World.load(world("roller_flat.toml"), set={"": 1})
    with pytest.raises(sixmat.WorldError, match="no empty parts"):
        sixmat.World.load(world("roller_flat.toml"), set={".": 1})


@pytest.mark.parametrize("threads", [1000, 257, -1])
def test_load_takes_threads_0_to_256_only(threads):
    with pytest.raises(sixmat.WorldError, match=f"'threads' = {threads} is out of range: it must be between 0 and 256"):
        sixmat.World.load(world("roller_flat.toml"), threads=threads)


def test_setting_threads_takes_0_to_256_only():
    w = sixmat.World.load(world("roller_flat.toml"), threads=1)
    for k in (1000, -1):
        with pytest.raises(sixmat.WorldError, match=f"w.threads: 'threads' = {k} is out of range"):
            w.threads = k
    assert w.threads == 1
    w.threads = 2
    assert w.threads == 2


Waiting = waiting_class()


def test_threads_are_not_changed_under_a_step_on_another_thread():
    text = '[simulation]\nthreads = 1\n[[entity]]\nname = "w"\nplugin = "python"\n'
    w = sixmat.World.from_text(text, "waiting", entities={"w": Waiting})
    t = threading.Thread(target=w.step, args=(1,))
    t.start()
    try:
        assert Waiting.entered.wait(60)
        with pytest.raises(RuntimeError, match="w.threads = 2: the world is being stepped on another thread"):
            w.threads = 2
    finally:
        Waiting.proceed.set()
        t.join()
    assert w.step_count == 1
    w.threads = 2  # between steps it is taken
    w.step(1)
    assert w.threads == 2


def test_a_checkpoint_never_replaces_a_fifo_or_a_link(tmp_path):
    w = sixmat.World.load(world("roller_flat.toml"), threads=1)
    w.step(3)
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    with pytest.raises(Exception, match="is a FIFO, not a regular file"):
        w.checkpoint(str(fifo))
    assert fifo.is_fifo()
    precious = tmp_path / "precious.txt"
    precious.write_text("precious\n")
    link = tmp_path / "link.ckpt"
    link.symlink_to(precious)
    with pytest.raises(Exception, match="is a symbolic link, not a regular file"):
        w.checkpoint(str(link))
    assert link.is_symlink() and precious.read_text() == "precious\n"
    w.checkpoint(str(tmp_path / "run.ckpt"))  # a regular file is written as before
    assert (tmp_path / "run.ckpt").stat().st_size > 0
    assert [p.name for p in tmp_path.iterdir() if ".tmp." in p.name] == []


@pytest.mark.parametrize("name", ["t.xyz", "t.nc"])
def test_a_trajectory_never_writes_into_a_fifo_or_through_a_link(tmp_path, name):
    fifo = tmp_path / ("fifo_" + name)
    os.mkfifo(fifo)
    with pytest.raises(Exception, match="is a FIFO, not a regular file"):
        sixmat.Trajectory(str(fifo))
    assert fifo.is_fifo()
    precious = tmp_path / "precious.txt"
    precious.write_text("precious\n")
    link = tmp_path / ("link_" + name)
    link.symlink_to(precious)
    with pytest.raises(Exception, match="is a symbolic link, not a regular file"):
        sixmat.Trajectory(str(link))
    assert link.is_symlink() and precious.read_text() == "precious\n"
    w = sixmat.World.load(world("roller_flat.toml"), threads=1)
    t = sixmat.Trajectory(str(tmp_path / name))  # a regular file is written as before
    t.write(w)
    assert t.frames == 1 and (tmp_path / name).stat().st_size > 0


def _exec_class(body):
    """A class made by exec: inspect cannot read its source."""
    space = {"sixmat": sixmat, "np": np}
    exec(f"class Blob(sixmat.PythonEntity):\n    particle_count = 1\n"
         f"    def initial_state(self):\n        return {{'p0': [[0.0, 5.0, 0.0]], 'd': 0.9}}\n"
         f"    def react(self, ctx):\n        return np.full((1, 3), {body})\n", space)
    return space["Blob"]


def test_a_class_without_source_is_known_by_its_compiled_code(tmp_path):
    text = '[simulation]\nthreads = 1\n[[entity]]\nname = "b"\nplugin = "python"\n'
    first = _exec_class("0.001")
    w = sixmat.World.from_text(text, "blob", entities={"b": first})
    w.step(3)
    ck = tmp_path / "blob.ckpt"
    w.checkpoint(str(ck))
    same = _exec_class("0.001")  # the same code again, as a new process would make it
    r = sixmat.World.resume(str(ck), entities={"b": same})
    r.step(2)
    w.step(2)
    assert r.state_csv() == w.state_csv()
    with pytest.raises(sixmat.WorldError, match="another build|differs"):
        sixmat.World.resume(str(ck), entities={"b": _exec_class("0.002")})
