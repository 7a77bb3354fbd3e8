"""Trajectories from Python: sixmat.Trajectory writes the file `sixmat run` writes, byte for byte."""
import pytest

import sixmat
from conftest import DATA, run_cli


@pytest.mark.parametrize("name", ["worms.xyz", "worms.nc"])
def test_the_same_file_as_the_program(tmp_path, name):
    run_cli("run", DATA / "good_trajectory.toml", "--out", tmp_path / "cli", "--quiet",
            "--set", f"output.trajectory={name}")
    w = sixmat.World.load(str(DATA / "good_trajectory.toml"), threads=1)
    t = sixmat.Trajectory(tmp_path / name)
    t.write(w)
    for _ in range(6):
        w.step(50)
        t.write(w)
    assert t.frames == 7
    del t  # closes the file
    assert (tmp_path / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()


def test_precision_is_checked(tmp_path):
    with pytest.raises(ValueError, match="float64"):
        sixmat.Trajectory(tmp_path / "a.nc", precision="float16")
    with pytest.raises(ValueError, match="NetCDF"):
        sixmat.Trajectory(tmp_path / "a.xyz", precision="float32")
