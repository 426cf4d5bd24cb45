"""Scenes of the examples as Python dicts: the twins of examples/cube-bounce.toml and
examples/yade-packing.toml, key for key, as a script would build them."""
import copy

CUBE_BOUNCE = {
    "simulation": {"dt": 2e-7, "gravity": [0, 0, -9.81], "damping": 0.0},
    "materials": [
        {"name": "ballast", "kn": 1.5e11, "friction": 0.6, "density": 2600},
        {"name": "steel", "kn": 1.5e12, "friction": 0.4, "density": 7800},
    ],
    "grains": {
        "box": [{"size": [0.04, 0.04, 0.04]}],
        "place": [{"shape": 0, "material": "ballast", "position": [0, 0, 0.0205], "velocity": [0, 0, -1.0]}],
    },
    "walls": [{"name": "floor", "type": "plane", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "steel"}],
    "stages": [{"name": "bounce", "time": 2e-3}],
    "output": {
        "every": 20,
        "history": "history.csv",
        "columns": ["time", "grain.0.z", "grain.0.vz", "wall.floor.force", "kinetic", "elastic_normal", "balance"],
        "final": "final.txt",
    },
}


def _yade_packing():
    steel = {"name": "steel", "kn": 1.5e12, "ks": 1.5e7, "friction": 0.4, "density": 7800}
    walls = [{"name": "floor", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "steel"}]
    for name, point, normal in [("xmin", [-0.15, 0, 0], [1, 0, 0]), ("xmax", [0.15, 0, 0], [-1, 0, 0]),
                                ("ymin", [0, -0.15, 0], [0, 1, 0]), ("ymax", [0, 0.15, 0], [0, -1, 0])]:
        walls.append({"name": name, "point": point, "normal": normal, "material": "steel"})
    walls.append({"name": "plate", "point": [0, 0, 0.28], "normal": [0, 0, -1], "material": "steel",
                  "motion": "fixed", "mass": 10.0, "force": 0.0})
    return {
        "simulation": {"dt": 4.3e-6, "gravity": [0, 0, -9.81], "damping": 0.3},
        "materials": [{"name": "ballast", "kn": 1.5e11, "ks": 1.5e6, "friction": 0.6, "density": 2600}, steel],
        "grains": {"yade": "../data/yade-packing-241.txt", "yade_material": "ballast", "merge_tolerance": 1e-7},
        "walls": walls,
        "stages": [
            {"name": "settle", "steps": 1500, "unbalanced": 0.05, "min_steps": 200},
            {"name": "load", "time": 0.03, "walls": {"plate": {"motion": "force", "force": {
                "kind": "haversine", "base": 0.0, "amplitude": 5000.0, "start": 0.007, "duration": 0.02}}}},
        ],
        "output": {
            "every": 100,
            "history": "history.csv",
            "columns": ["step", "time", "stage", "unbalanced", "kinetic", "contacts", "wall_contacts", "coordination",
                        "wall.plate.applied", "wall.plate.force", "wall.plate.displacement", "wall.floor.force",
                        "balance"],
            "final": "final.txt",
        },
    }


YADE_PACKING = _yade_packing()


def cube_bounce():
    return copy.deepcopy(CUBE_BOUNCE)


def yade_packing():
    return copy.deepcopy(YADE_PACKING)
