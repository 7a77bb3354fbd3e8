"""sixmat for Python: load a world, step it, read and set its state as NumPy
arrays, checkpoint it, and write entities in Python (docs/python.md).

    import sixmat
    w = sixmat.World.load("worlds/roller_flat.toml", set={"entity.roller.yaw": 5.0})
    w.step(1000)
    print(w.entity("roller").centroid)
"""
from ._support import ClosedError, Diverged, Error, Param, PythonEntity, WorldError
from ._core import (Entity, StepContext, TerrainQueries, Trajectory, World, WorldState, plugin_search_path,
                    plugins, version)

__version__ = version()

__all__ = [
    "World", "Entity", "StepContext", "WorldState", "TerrainQueries", "Trajectory", "PythonEntity", "Param",
    "Error", "WorldError", "Diverged", "ClosedError", "plugins", "plugin_search_path", "version",
]
