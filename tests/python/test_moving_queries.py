"""An entity written in Python senses the others through its step context:
ctx.nearest_moving, ctx.moving_within and ctx.contact_candidates, held
against a scan of the world's positions."""
import numpy as np

import sixmat


class Sensor(sixmat.PythonEntity):
    """A row of particles along x whose React records what the queries find."""
    params = {"count": sixmat.Param(4, min=1, max=50), "x0": 0.0}
    seen = []

    def __init__(self, values):
        super().__init__(values)
        self.particle_count = values["count"]
        self.x0 = values["x0"]

    def initial_state(self):
        n = self.particle_count
        return {"p0": np.stack([self.x0 + 1.5 * np.arange(n), np.full(n, 1.0), np.zeros(n)], axis=1), "d": 0.5}

    def part_names(self):
        return ["head"] + ["body"] * (self.particle_count - 1)

    def react(self, ctx):
        p = np.array(ctx.world.p)[:ctx.world.moving_count]
        x = ctx.p[0] + np.array([0.25, 0.0, 0.0])
        Sensor.seen.append((ctx.block, p, x, ctx.nearest_moving(x, exclude_own=True),
                            ctx.moving_within(x, 2.0), ctx.contact_candidates(ctx.block.start)))
        return np.zeros((self.particle_count, 3))


def test_the_step_context_sees_the_other_entities():
    text = """
[simulation]
threads = 2
[[entity]]
name = "left"
plugin = "python"
count = 3
[[entity]]
name = "right"
plugin = "python"
count = 4
x0 = 3.5
"""
    Sensor.seen = []
    w = sixmat.World.from_text(text, "sensors", entities={"left": Sensor, "right": Sensor})
    w.step(1)
    assert len(Sensor.seen) == 2
    names = {0: "left", 1: "right"}
    for block, p, x, nearest, within, touching in Sensor.seen:
        d2 = ((p - x) ** 2).sum(axis=1)
        own = np.zeros(len(p), dtype=bool)
        own[block] = True
        others = np.where(~own)[0]
        k = others[np.argmin(d2[others])]
        assert nearest["index"] == k and nearest["distance_sq"] == d2[k]
        assert nearest["entity_name"] == names[nearest["entity"]]
        assert nearest["part"] == ("head" if k in (0, 3) else "body")
        assert [f["index"] for f in within] == [j for j in range(len(p)) if d2[j] < 4.0]
        i = block.start
        e2 = ((p - p[i]) ** 2).sum(axis=1)
        assert [f["index"] for f in touching] == [j for j in range(len(p)) if not own[j] and 0 < e2[j] < 4.0]  # no own collisions by default
    Sensor.seen.sort(key=lambda s: s[0].start)
    # The right row's first particle is 0.5 + 0.25 from the left row's last: a contact across entities.
    assert Sensor.seen[1][3]["entity_name"] == "left"
