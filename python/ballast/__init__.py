"""ballast: DEM of railway ballast with convex polyhedral grains, from Python (docs/python.md).

    import ballast
    sim = ballast.Simulation("examples/cube-bounce.toml", out="runs/cube")
    sim.step(1000)
    print(sim.positions[0], sim.energies["kinetic"])

Areas: geometry (ConvexPolyhedron, Pose, intersect), shape libraries (ShapeLibrary), scenes and runs
(Scene, Simulation, TimeFunction, run_scene), the oedometer (oedometer), outputs (read_run).
Errors: InputError (a ValueError, the command line's message FILE:LINE: 'key': ...), OutputError (an
OSError), GeometryError (a ValueError).
"""
from . import _numpy  # noqa: F401  (before the extension: it returns numpy arrays)
from ._ballast import (
    ConvexPolyhedron,
    GeometryError,
    Grain,
    InputError,
    Intersection,
    OutputError,
    Pose,
    Scene,
    ShapeLibrary,
    Simulation,
    TimeFunction,
    __version__,
    intersect,
    oedometer_preset_text,
    oedometer_presets,
)
from .oedometer import oedometer, oedometer_scene, run_scene
from .outputs import RunFolder, read_csv, read_run
from .scene import from_dict, to_toml

Scene.from_dict = staticmethod(from_dict)

__all__ = [
    "ConvexPolyhedron", "GeometryError", "Grain", "InputError", "Intersection", "OutputError", "Pose", "RunFolder",
    "Scene", "ShapeLibrary", "Simulation", "TimeFunction", "__version__", "from_dict", "intersect", "oedometer",
    "oedometer_preset_text", "oedometer_presets", "oedometer_scene", "read_csv", "read_run", "run_scene", "to_toml",
]
