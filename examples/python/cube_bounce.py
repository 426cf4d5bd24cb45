"""The cube bounce (examples/cube-bounce.toml) driven from Python.

A 40 mm ballast cube falls face-down onto a steel floor without damping. A callback every 20 steps
(YADE's PyRunner) records its height, speed and the floor's force; at the end the script compares the
contact time with pi sqrt(m / (kn A)) and the rebound speed with the impact speed.

    python3 examples/python/cube_bounce.py [OUT_DIR]      (default: cube-bounce-py)
"""
import os
import sys

import ballast  # before numpy: it makes the build's numpy importable where the interpreter has none

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
out = sys.argv[1] if len(sys.argv) > 1 else "cube-bounce-py"

sim = ballast.Simulation(os.path.join(here, "..", "cube-bounce.toml"), out=out)
samples = []
sim.add_callback(lambda s: samples.append((s.time, s.positions[0, 2], s.velocities[0, 2], s.wall("floor")["force"])),
                 every=20)
sim.run()

t, z, vz, force = np.array(samples).T
touching = t[force > 0]
m = sim.masses[0]
steel, grain = sim.materials[1], sim.materials[0]
kn = grain["kn"] * steel["kn"] / (grain["kn"] + steel["kn"])  # in series
theory = np.pi * np.sqrt(m / (kn * 0.04 ** 2))
print("ballast %s: %d steps of %g s, outputs in %s" % (ballast.__version__, sim.step_count, sim.dt, sim.out_dir))
print("contact time   %.4g s (pi sqrt(m / (kn A)) = %.4g s; sampled every 20 steps)" % (touching[-1] - touching[0], theory))
print("impact speed   %.6f m/s, rebound speed %.6f m/s" % (-vz[force > 0][0], vz[-1]))
print("highest force  %.4g N at t = %.4g s" % (force.max(), t[np.argmax(force)]))
print("energy balance %.3g J of %.4g J" % (sim.energies["balance"], sim.energies["initial"]))
