"""A formula entity (docs/formulas.md) from Python as from the program: the
formula Inchworm steps to the bits of the C++ plugin's, its keys are set as
a plugin's are, and a checkpoint resumes it bit for bit."""
import pytest

import sixmat
from conftest import world


def rows(world_):
    """The state's numbers, without the entity's plugin-dependent names."""
    return [line.split(",")[3:] for line in world_.state_csv().splitlines()[1:]]


@pytest.mark.parametrize("threads", [1, 2])
def test_the_formula_inchworm_steps_to_its_twins_bits(threads):
    formula = sixmat.World.load(world("formula_inchworm_flat.toml"), threads=threads)
    plugin = sixmat.World.load(world("inchworm_flat.toml"), threads=threads)
    formula.step(300)
    plugin.step(300)
    assert rows(formula) == rows(plugin)


def test_a_formula_key_is_set_at_load_as_a_plugins_is():
    changed = {"entity.worm.half_cycle": 600}
    formula = sixmat.World.load(world("formula_inchworm_flat.toml"), threads=1, set=changed)
    plugin = sixmat.World.load(world("inchworm_flat.toml"), threads=1, set=changed)
    as_declared = sixmat.World.load(world("formula_inchworm_flat.toml"), threads=1)
    for w in (formula, plugin, as_declared):
        w.step(700)
    assert rows(formula) == rows(plugin)
    assert rows(formula) != rows(as_declared)
    with pytest.raises(Exception, match="no_such_key"):
        sixmat.World.load(world("formula_inchworm_flat.toml"), set={"entity.worm.no_such_key": 1})
    with pytest.raises(Exception, match="half_cycle"):
        sixmat.World.load(world("formula_inchworm_flat.toml"), set={"entity.worm.half_cycle": 0})


def test_a_formula_entity_resumes_bit_for_bit(tmp_path):
    w = sixmat.World.load(world("formula_roller_flat.toml"), threads=1)
    w.step(40)
    w.checkpoint(str(tmp_path / "run.ckpt"))
    resumed = sixmat.World.resume(str(tmp_path / "run.ckpt"))
    w.step(25)
    resumed.step(25)
    assert resumed.state_csv() == w.state_csv()
