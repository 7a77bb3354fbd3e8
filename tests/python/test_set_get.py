"""Setting the state between steps, and overrides at load."""
import numpy as np
import pytest

import sixmat
from conftest import ROOT, world


@pytest.fixture
def w():
    return sixmat.World.load(world("roller_flat.toml"), threads=1)


def test_set_velocities_of_a_block(w):
    e = w.entity("roller")
    v = np.tile([0.0, 0.0, 1.5], (e.count, 1))
    w.set_velocities(e.block, v)
    assert np.array_equal(e.v, v)
    w.set_velocities(e.first, v * 2)  # the first row also works
    assert np.array_equal(w.v[e.block], v * 2)


def test_set_positions_then_step_equals_a_world_started_there(w):
    e = w.entity("roller")
    moved = e.p + np.array([2.0, 0.0, 3.0])
    w.set_positions(e.block, moved)
    assert np.array_equal(e.p, moved)
    text = (ROOT / "worlds/roller_flat.toml").read_text()
    there = sixmat.World.from_text(text, "roller_flat", threads=1)
    there.set_positions(0, moved)
    w.step(200)
    there.step(200)
    assert np.array_equal(w.p, there.p) and np.array_equal(w.v, there.v)


def test_a_single_row(w):
    w.set_velocities(3, [0.5, 0.0, 0.0])
    assert list(w.v[3]) == [0.5, 0.0, 0.0]


def test_a_slice_outside_the_world_is_refused_not_clipped(w):
    n = w.moving
    before = w.p.copy()
    with pytest.raises(ValueError, match=rf"the slice {n + 61}:{n + 81} is outside the world's moving rows 0:{n}"):
        w.set_positions(slice(n + 61, n + 81), np.zeros((20, 3)))
    with pytest.raises(ValueError, match=rf"the slice {n - 9}:{n + 11} is outside"):
        w.set_velocities(slice(n - 9, n + 11), np.zeros((20, 3)))
    with pytest.raises(ValueError, match=rf"the slice {-n - 1}: is outside"):
        w.set_positions(slice(-n - 1, None), np.zeros((n + 1, 3)))
    with pytest.raises(ValueError, match="is outside the world's moving rows"):
        w.set_positions(slice(0, 2**70), np.zeros((n, 3)))
    assert np.array_equal(w.p, before)
    # From the end of the moving rows, within them (w.p also holds the terrain's).
    w.set_positions(slice(-3, None), before[n - 3:n] + 1.0)
    assert np.array_equal(w.p[n - 3:n], before[n - 3:n] + 1.0)


def test_checked_shape_rows_and_values(w):
    e = w.entity("roller")
    with pytest.raises(ValueError, match=r"expected shape \(k, 3\), got \(4, 2\)"):
        w.set_velocities(e.block, np.zeros((4, 2)))
    with pytest.raises(ValueError, match="rows of values for a slice of"):
        w.set_velocities(e.block, np.zeros((e.count - 1, 3)))
    with pytest.raises(sixmat.WorldError, match="not within the moving particles"):
        w.set_positions(w.moving - 1, np.zeros((2, 3)))
    bad = e.p.copy()
    bad[5, 1] = np.nan
    with pytest.raises(sixmat.WorldError, match=r"entity 'roller' .*particle 5.*not finite"):
        w.set_positions(e.block, bad)
    with pytest.raises(ValueError, match="step 1"):
        w.set_velocities(slice(0, e.count, 2), np.zeros(((e.count + 1) // 2, 3)))


def test_override_equals_an_edited_file():
    text = (ROOT / "worlds/roller_flat.toml").read_text()
    assert "yaw = 0.0" in text
    edited = sixmat.World.from_text(text.replace("yaw = 0.0", "yaw = 5.0", 1), "edited", threads=1)
    overridden = sixmat.World.load(world("roller_flat.toml"), set={"entity.roller.yaw": 5.0, "simulation.threads": 1})
    assert overridden.entity("roller").yaw == 5.0
    assert np.array_equal(edited.p, overridden.p)
    edited.step(300)
    overridden.step(300)
    assert np.array_equal(edited.p, overridden.p)
    assert "--set entity.roller.yaw=5.0" in overridden.text


def test_override_values_of_each_type():
    w = sixmat.World.load(world("roller_flat.toml"), set={
        "simulation.steps": 7, "simulation.collide_entities": False, "terrain.0.shape": "flat",
        "entity.roller.position": np.array([1.0, 0.0, 2.0])})
    assert w.planned_steps == 7
    assert list(w.entity("roller").position) == [1.0, 0.0, 2.0]


def test_threads(w):
    w.threads = 2
    assert w.threads == 2
    one = sixmat.World.load(world("roller_flat.toml"), threads=1)
    w.step(300)
    one.step(300)
    assert np.array_equal(w.p, one.p)
