"""The paper's large oedometer test written the way a YADE script is, and its Fig. 4.

Where YADE appends materials and bodies to O, lists engines and runs O.run(), this script writes the
same test as a scene of Python dicts (materials, a grain fill, walls, stages: the soft preset,
examples/oedometer/soft.toml, key for key, so it runs exactly what `ballast oedometer --preset soft`
runs), steps it with a PyRunner-like callback printing progress, and plots the load-displacement
curve with matplotlib (python3-matplotlib; without it the plot is skipped: the run folder has its own
fig4_load_displacement.png). The full test takes about 4 minutes on two cores; --quick runs a
12-grain miniature in seconds.

    python3 examples/python/oedometer_yade_style.py [--out DIR] [--threads N] [--seed S] [--quick]
"""
import argparse
import math
import os

import ballast  # before numpy: it makes the build's numpy importable where the interpreter has none

import numpy as np


def scene(seed=1, quick=False):
    """The soft preset as dicts. quick: 12 grains in a 0.25 m fill, short stages, a 2 kN peak."""
    kn = 1.5e11  # ballast, N/m^3 (Table 1); steel is 10 x stiffer; ks = kn x 1e-5
    g = 9.81
    R = 0.15  # the 300 mm cylinder
    plate_mass = 7800 * math.pi * R ** 2 * 0.02  # a 20 mm steel plate: 11 kg
    peak, surcharge, T = (2000.0, 250.0, 0.004) if quick else (1.5e6, 250.0, 0.5)

    # O.materials.append(...): ballast and steel.
    materials = [
        {"name": "ballast", "kn": kn, "ks": kn * 1e-5, "friction": 0.1, "density": 2600},  # friction 0.6 after deposition
        {"name": "steel", "kn": 10 * kn, "ks": 10 * kn * 1e-5, "friction": 0.4, "density": 7800},
    ]
    # O.bodies.append(...): Voronoi grains (section 2) placed one by one at random in the cylinder.
    fill = {"count": 12 if quick else 400, "trials": 200000, "seed": seed, "material": "ballast",
            "scale_min": 0.03, "scale_max": 0.045,
            "region": {"type": "cylinder", "point": [0, 0, 0], "radius": R, "height": 0.25 if quick else 1.0}}
    walls = [
        {"name": "floor", "point": [0, 0, 0], "normal": [0, 0, 1], "material": "steel"},
        {"name": "cylinder", "type": "cylinder", "point": [0, 0, 0], "radius": R, "material": "steel"},
        # The plate enters after the trim, put on the highest grain; its load is the surcharge, its weight included.
        {"name": "plate", "point": [0, 0, 0], "normal": [0, 0, -1], "on_grains": True, "enter": "settling",
         "material": "steel", "motion": "force", "mass": plate_mass, "force": surcharge,
         "force_includes_weight": True},
    ]
    # O.engines and O.run(): the phases as stages, each with its stop. At rest: the unbalanced force
    # ratio and the kinetic energy per grain low, and once it is on, the plate still.
    rest = {"unbalanced": 0.02, "kinetic_per_grain": 1e-4}
    plate_rest = dict(rest, wall="plate", wall_speed=1e-3, wall_force=0.05)
    stages = [
        {"name": "deposition", "time": 0.01 if quick else 3.0, "rest": rest, "min_time": 0.005 if quick else 0.25},
        {"name": "settling", "remove_above": 0.1 if quick else 0.18, "gravity": [0, 0, -g], "friction": {"ballast": 0.6},
         "time": 0.002 if quick else 1.0, "rest": plate_rest, "min_time": 0.001 if quick else 0.02},
        # The vibration table under the mould (floor and cylinder): 0.24 mm at 50 Hz for 20 periods,
        # then rest; quick: 2 periods at 1 kHz.
        {"name": "vibration", "time": 0.004 if quick else 1.4, "rest": plate_rest, "min_time": 0.003 if quick else 0.42,
         "walls": {w: {"vibration": {"amplitude": 0.00024, "frequency": 1000 if quick else 50,
                                     "duration": 0.002 if quick else 0.4, "origin": "stage"}}
                   for w in ("floor", "cylinder")}},
        {"name": "loading", "time": T, "snapshots": {"start": True, "times": [T / 2], "end": True},
         "walls": {"plate": {"force": {"kind": "half_sine", "base": surcharge, "amplitude": peak - surcharge,
                                       "start": 0.0, "duration": T, "origin": "stage"}}}},
    ]
    return {
        "simulation": {"dt": 4.3e-6, "gravity": [0, 0, -5 * g], "damping": 0.3},  # 5 g while the grains fall
        "materials": materials,
        "grains": {"fill": [fill]},
        "walls": walls,
        "stages": stages,
        "output": {"every": 1000, "vtu_prefix": "oedometer", "log": "oedometer.log",
                   "columns": ["step", "time", "stage", "grains", "unbalanced", "kinetic", "contacts", "wall_contacts",
                               "wall.plate.applied", "wall.plate.force", "wall.plate.z", "balance"]},
        "report": {"kind": "oedometer", "preset": "soft", "plate": "plate", "container": "cylinder", "stage": "loading",
                   "points": 100 if quick else 2500, "specimen_radius": R, "specimen_height": 0.15,
                   "peak_force": peak, "figures": ["png"]},
    }


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--out", default="oedometer-py")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--quick", action="store_true", help="a 12-grain miniature")
    args = p.parse_args()

    sim = ballast.Simulation(ballast.Scene.from_dict(scene(args.seed, args.quick), name="oedometer.toml"),
                             out=args.out, threads=args.threads)
    print("%d grains placed; dt %g s" % (int(sim.alive.sum()), sim.dt))

    # PyRunner(iterPeriod=N, command=...): progress while it runs.
    def progress(s):
        plate = s.wall("plate") if "plate" in [w["name"] for w in s.walls] else None
        print("%-10s step %7d  t = %.4f s  unbalanced %.3g  kinetic %.3g J%s" % (
            s.stage_name, s.step_count, s.time, s.measures["unbalanced"], s.energies["kinetic"],
            "  plate F %.4g N, z %.4f m" % (plate["applied"], plate["point"][2]) if plate else ""))

    sim.add_callback(progress, every=500 if args.quick else 20000)
    for record in sim.run():
        print("stage %-10s %7d steps, %.4g s simulated, stopped by %s" % (record["name"], record["steps"],
                                                                          record["simulated_time"], record["stop"]))

    run = ballast.read_run(args.out)
    c, s = run.curves, run.summary
    print("peak u %.2f mm, residual u %.2f mm, unloading stiffness %.3g N/m" % (
        1e3 * s["peak_displacement"], 1e3 * s["residual_displacement"], s["unloading_stiffness"]))

    # Fig. 4: the load on the plate against its settlement.
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed (apt-get install python3-matplotlib): no plot; see %s" %
              os.path.join(args.out, "fig4_load_displacement.png"))
        return
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(-1e3 * c["u"], -1e-6 * c["F"], lw=2, label="soft, seed %d" % args.seed)
    ax.set_xlabel("settlement -u (mm)")
    ax.set_ylabel("load -F (MN)")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.legend()
    fig.tight_layout()
    path = os.path.join(args.out, "fig4_python.png")
    fig.savefig(path, dpi=100)
    print("Fig. 4:", path)


if __name__ == "__main__":
    main()
