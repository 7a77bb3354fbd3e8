"""step() releases the GIL: worlds step on Python threads side by side, with
the same bits as one after the other; entities written in Python take it back."""
import threading

import pytest

import sixmat
from conftest import ROOT, waiting_class, world
from inchworm import Inchworm, python_world_text


def bits(w):
    return w.p.tobytes() + w.v.tobytes() + w.m.tobytes()


def test_two_worlds_on_two_threads_equal_one_after_the_other():
    steps = 2000  # the Roller leaves the flat road later and spins up (docs/model.md section 7.2)
    files = [world("inchworm_flat.toml"), world("roller_flat.toml")]
    alone = []
    for f in files:
        w = sixmat.World.load(f, threads=1)
        w.step(steps)
        alone.append(bits(w))
    worlds = [sixmat.World.load(f, threads=1) for f in files]
    start = threading.Barrier(len(worlds))

    def run(w):
        start.wait()
        w.step(steps)

    threads = [threading.Thread(target=run, args=(w,)) for w in worlds]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [bits(w) for w in worlds] == alone


def test_other_python_threads_run_while_a_world_steps():
    w = sixmat.World.load(world("inchworm_flat.toml"), threads=1)
    stop = threading.Event()
    ticks = [0]

    def count():
        while not stop.is_set():
            ticks[0] += 1

    t = threading.Thread(target=count)
    t.start()
    try:
        before = ticks[0]
        w.step(20000)  # held for the whole call, the GIL would stop the counter
        during = ticks[0] - before
    finally:
        stop.set()
        t.join()
    assert during > 1000


def test_python_entities_on_several_threads_equal_one():
    text = python_world_text(ROOT / "worlds/two_inchworms.toml")
    names = [line.split('"')[1] for line in text.splitlines() if line.startswith("name =")]
    worlds = [sixmat.World.from_text(text, "two", threads=k, entities={n: Inchworm for n in names})
              for k in (1, 2)]
    assert worlds[1].threads == 2
    for w in worlds:
        w.step(1500)
    assert bits(worlds[0]) == bits(worlds[1])


Waiting = waiting_class()


def test_one_world_is_stepped_by_one_thread_at_a_time():
    text = '[simulation]\nthreads = 1\n[[entity]]\nname = "w"\nplugin = "python"\n'
    w = sixmat.World.from_text(text, "waiting", entities={"w": Waiting})
    t = threading.Thread(target=w.step, args=(1,))
    t.start()
    assert Waiting.entered.wait(60)
    with pytest.raises(RuntimeError, match="the world is being stepped on another thread"):
        w.step(1)
    with pytest.raises(RuntimeError, match="stepped on another thread"):
        w.set_velocities(0, [[1.0, 0.0, 0.0]])
    w.close()  # the step on the other thread keeps its world until it ends
    Waiting.proceed.set()
    t.join()
    with pytest.raises(sixmat.ClosedError):
        w.step(1)
