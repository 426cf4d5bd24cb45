"""Runs driven from Python: a dict-built scene gives the bytes of its TOML twin under `ballast run`,
however the steps are grouped; the state arrays hold the right numbers; callbacks change parameters
between steps; checkpoints continue with the same bytes; stepping releases the GIL; Ctrl-C stops a
step loop cleanly."""
import os
import signal
import threading
import time

import numpy as np
import pytest

import ballast
import scenes
from conftest import SANITIZED, cli, read, source

KN_STEEL_BALLAST = 1.5e11 * 1.5e12 / (1.5e11 + 1.5e12)


def same_outputs(a, b, files=("history.csv", "final.txt")):
    for f in files:
        assert read(os.path.join(a, f)) == read(os.path.join(b, f)), f


def cli_run(scene, out):
    code, _, err = cli("run", scene, "--out", out)
    assert code == 0, err
    return out


def yade_packing_pair(work):
    """The TOML scene and its dict twin: examples/yade-packing.toml itself, or under the sanitizers a
    copy with short stages (the same change in both)."""
    d = scenes.yade_packing()
    if not SANITIZED:
        return source("examples", "yade-packing.toml"), d, source("examples")
    text = open(source("examples", "yade-packing.toml")).read()
    text = text.replace("steps = 1500", "steps = 40").replace("time = 0.03", "time = 0.0002")
    text = text.replace('"../data/', '"%s/' % source("data"))
    d["stages"][0]["steps"], d["stages"][1]["time"] = 40, 0.0002
    d["grains"]["yade"] = source("data", "yade-packing-241.txt")
    path = work / "yade-packing.toml"
    path.write_text(text)
    return path, d, work


def test_python_built_yade_packing_gives_the_history_of_ballast_run(work):
    toml, d, base = yade_packing_pair(work)
    cli_run(toml, work / "cli")
    sim = ballast.Simulation(ballast.Scene.from_dict(d, base_dir=base), out=work / "py", threads=2)
    records = sim.run()
    assert sim.finished and [r["name"] for r in records] == ["settle", "load"]
    same_outputs(work / "cli", work / "py")
    # The history as arrays is the file's.
    h, f = sim.history, ballast.read_run(work / "cli").history
    assert list(h) == list(f) and all(np.array_equal(h[k], f[k], equal_nan=True) for k in h)


def test_steps_in_any_grouping_give_the_same_bytes(work):
    cli_run(source("examples", "cube-bounce.toml"), work / "cli")
    for name, chunk in (("ones", 1), ("primes", 137)):
        sim = ballast.Simulation(scenes.cube_bounce(), out=work / name)
        steps = 0
        while not sim.finished:
            steps += sim.step(chunk)
        assert steps == sim.step_count == 10000
        same_outputs(work / "cli", work / name)
    sim = ballast.Simulation(ballast.Scene.load(source("examples", "cube-bounce.toml")), out=work / "stage")
    rec = sim.run_stage()
    assert rec["name"] == "bounce" and rec["stop"] == "time" and rec["steps"] == 10000 and sim.finished
    assert sim.run_stage() is None and sim.step(5) == 0
    same_outputs(work / "cli", work / "stage")


def test_run_stage_stops_where_each_stage_ends(work):
    cli_run(source("examples", "incline.toml"), work / "cli")
    sim = ballast.Simulation(source("examples", "incline.toml"), out=work / "py")
    assert (sim.stage, sim.stage_name) == (0, "slide")
    rec = sim.run_stage()
    assert (rec["name"], rec["stop"], rec["steps"]) == ("slide", "time", 50000)
    assert (sim.stage, sim.stage_name, sim.step_count) == (1, "stick", 50000)
    assert sim.damping == 0.3 and sim.materials[0]["friction"] == 1.0  # the stage's changes are made
    sim.run()
    assert [r["name"] for r in sim.stages] == ["slide", "stick"]
    same_outputs(work / "cli", work / "py", files=("history.csv",))


def test_state_arrays_hold_the_right_numbers(work):
    sim = ballast.Simulation(scenes.cube_bounce(), out=work / "py")
    m = 2600 * 0.04 ** 3
    assert sim.body_count == 1 and sim.alive.tolist() == [True]
    assert np.array_equal(sim.positions, [[0, 0, 0.0205]])
    assert np.array_equal(sim.velocities, [[0, 0, -1.0]])
    assert np.array_equal(sim.orientations, [[1, 0, 0, 0]])
    assert sim.masses[0] == pytest.approx(m, rel=1e-15)
    assert sim.inertia[0] == pytest.approx(np.full(3, m * 2 * 0.04 ** 2 / 12), rel=1e-14)
    assert sim.shape_ids.tolist() == [0] and sim.material_ids.tolist() == [0]
    assert sim.shape(0).volume == pytest.approx(0.04 ** 3, rel=1e-14)
    # Free fall (0.5 mm above the floor): leapfrog, v(n) = v0 + n g dt.
    sim.step(1000)
    dt = sim.dt
    assert dt == 2e-7 and sim.time == pytest.approx(1000 * dt, rel=1e-12)
    assert sim.velocities[0] == pytest.approx([0, 0, -1 - 9.81 * 1000 * dt], rel=1e-12)
    assert sim.positions[0, 2] == pytest.approx(0.0205 - 1000 * dt - 9.81 * dt * dt * 1000 * 1001 / 2, rel=1e-12)
    assert sim.wall_contacts()["grain"].size == 0 and np.array_equal(sim.forces, [[0, 0, 0]])
    h = sim.history
    assert h["time"][-1] == pytest.approx(sim.time, rel=1e-9)
    assert h["grain.0.z"][-1] == pytest.approx(sim.positions[0, 2], rel=1e-9)
    assert sim.energies["kinetic"] == pytest.approx(0.5 * m * sim.velocities[0, 2] ** 2, rel=1e-12)
    # In contact with the floor: the overlap is a slab under the cube, |Fn| = kn V along +z.
    # Step 2700: the bounce lasts pi sqrt(m / (kn A)) = 435 steps from step ~2500. A step's contacts are
    # found at the poses it began with.
    sim.step(1699)
    depth = 0.02 - sim.positions[0, 2]
    sim.step(1)
    c = sim.wall_contacts()
    assert c["wall"].tolist() == [0] and c["grain"].tolist() == [0]
    assert np.array_equal(c["normal"], [[0, 0, 1]])
    assert depth > 0 and c["volume"][0] == pytest.approx(0.04 * 0.04 * depth, rel=1e-9)
    assert c["normal_force"][0] == pytest.approx(KN_STEEL_BALLAST * c["volume"][0], rel=1e-12)
    assert c["force"][0] == pytest.approx([0, 0, c["normal_force"][0]], rel=1e-12, abs=1e-9)
    assert c["point"][0, 2] == pytest.approx(-depth / 2, rel=1e-9)
    assert c["area"][0] == pytest.approx(0.04 * 0.04, rel=1e-12)  # the slab's cross-section
    assert c["ks"][0] == pytest.approx(1.5e6 * 1.5e7 / (1.5e6 + 1.5e7), rel=1e-12)  # the materials' ks in series (paper's model)
    assert np.array_equal(sim.forces[0], c["force"][0])  # the one contact is the whole resultant
    assert sim.wall("floor")["force"] == pytest.approx(c["normal_force"][0], rel=1e-12)
    assert sim.measures["wall_contacts"] == 1 and sim.measures["contacts"] == 0
    assert sim.contacts()["a"].size == 0
    e = sim.energies
    assert e["elastic_normal"] > 0 and abs(e["balance"]) < 1e-3 * e["initial"]
    h = sim.history  # its last row is this step (every 20)
    for k in ("kinetic", "elastic_normal", "balance"):
        assert h[k][-1] == pytest.approx(e[k], rel=1e-9)
    assert h["wall.floor.force"][-1] == pytest.approx(c["normal_force"][0], rel=1e-9)


def test_grain_contacts_are_the_kernels_intersections(work):
    toml, d, base = yade_packing_pair(work)
    sim = ballast.Simulation(ballast.Scene.from_dict(d, base_dir=base), out=work / "py")
    sim.step(2)
    pos, rot = sim.positions, sim.orientations
    sim.step(1)  # its contacts are found at the poses it began with
    c = sim.contacts()
    n = sim.measures["contacts"]
    assert n > 100 and all(v.shape[0] == n for v in c.values())
    assert np.all(c["a"] < c["b"])
    assert np.allclose(np.linalg.norm(c["normal"], axis=1), 1.0, rtol=0, atol=1e-14)
    for k in range(0, n, max(1, n // 25)):
        a, b = c["a"][k], c["b"][k]
        r = ballast.intersect(sim.shape(a), ballast.Pose(pos[a], rot[a]), sim.shape(b), ballast.Pose(pos[b], rot[b]))
        assert r.volume == c["volume"][k]
        assert np.array_equal(r.centroid, c["point"][k])
        assert np.array_equal(r.normal, c["normal"][k])
    # The force on b: |Fn| along the normal plus the shear spring.
    assert c["force"] == pytest.approx(c["normal_force"][:, None] * c["normal"] + c["shear_force"], rel=1e-9, abs=1e-9)
    assert c["shear_magnitude"] == pytest.approx(np.linalg.norm(c["shear_force"], axis=1), rel=1e-9, abs=1e-12)
    # Each body's resultant is its contacts' forces.
    w = sim.wall_contacts()
    f = np.zeros_like(sim.positions)
    for k in range(n):
        f[c["b"][k]] += c["force"][k]
        f[c["a"][k]] -= c["force"][k]
    for k in range(w["grain"].size):
        f[w["grain"][k]] += w["force"][k]
    assert sim.forces == pytest.approx(f, rel=1e-12, abs=1e-12)


def test_callbacks_change_gravity_friction_and_walls_between_steps(work):
    sim = ballast.Simulation(scenes.cube_bounce(), out=work / "py")
    seen, v = [], {}

    def weightless(s):
        seen.append(s.step_count)
        if s.step_count == 100:
            s.gravity = [0, 0, 0]
            v[100] = s.velocities[0].copy()

    cb = sim.add_callback(weightless, every=100)
    sim.step(1000)
    assert seen == list(range(100, 1001, 100))
    assert np.array_equal(sim.gravity, [0, 0, 0])
    assert np.array_equal(sim.velocities[0], v[100])  # no force, no damping: the velocity stays, bit for bit
    sim.remove_callback(cb)
    sim.step(10)
    assert seen[-1] == 1000
    sim.set_friction("ballast", 0.3)
    assert sim.materials[0]["friction"] == 0.3
    # The floor moves up at 0.5 m/s from here on.
    z0, t0 = sim.wall("floor")["point"][2], sim.time
    sim.set_wall("floor", motion="velocity", velocity=ballast.TimeFunction.constant(0.5))
    sim.step(100)
    assert sim.wall("floor")["motion"] == "velocity"
    assert sim.wall("floor")["point"][2] - z0 == pytest.approx(0.5 * (sim.time - t0), rel=1e-9)
    with pytest.raises(ValueError, match="needs a mass"):
        sim.set_wall("floor", motion="force")
    with pytest.raises(KeyError, match="no wall 'roof'"):
        sim.wall("roof")
    with pytest.raises(ValueError):
        sim.add_callback(print, every=0)

    def fails(s):
        raise RuntimeError("from the callback")

    sim.add_callback(fails, every=7)
    with pytest.raises(RuntimeError, match="from the callback"):
        sim.step(100)
    assert sim.step_count % 7 == 0  # it stopped at the callback's step


def test_time_functions():
    f = ballast.TimeFunction.haversine(base=1.0, amplitude=4.0, start=2.0, duration=1.0)
    assert (f(0.0), f(2.5), f(3.5)) == (1.0, 5.0, 1.0)
    g = ballast.TimeFunction.table([0, 1], [0, 10])
    assert (g(-1), g(0.25), g(2)) == (0.0, 2.5, 10.0)
    assert ballast.TimeFunction.half_sine(0, 2, 0, 1)(0.5) == 2.0
    with pytest.raises(ValueError, match="increase"):
        ballast.TimeFunction.table([1, 0], [0, 1])


def test_checkpoint_continues_with_the_same_bytes(work):
    cli_run(source("examples", "cube-bounce.toml"), work / "cli")
    sim = ballast.Simulation(scenes.cube_bounce(), out=work / "a")
    sim.step(3333)
    path = sim.checkpoint(work / "at3333.ckpt")
    assert path == str(work / "at3333.ckpt")
    sim.run()
    again = ballast.Simulation.restart(work / "at3333.ckpt", out=work / "b")
    assert again.step_count == 3333 and np.array_equal(again.history["time"], ballast.read_csv(work / "cli" / "history.csv")["time"][:len(again.history["time"])])
    again.run()
    same_outputs(work / "cli", work / "a")
    same_outputs(work / "cli", work / "b")
    # The command line continues a Python checkpoint too.
    code, _, err = cli("run", "--restart", work / "at3333.ckpt", "--out", work / "c")
    assert code == 0, err
    same_outputs(work / "cli", work / "c")
    with pytest.raises(ballast.InputError, match="not a BALLAST-CHECKPOINT file"):
        ballast.Simulation.restart(source("examples", "cube-bounce.toml"))


def test_stepping_releases_the_gil_and_guards_the_state(work):
    toml, d, base = yade_packing_pair(work)
    sim = ballast.Simulation(ballast.Scene.from_dict(d, base_dir=base), out=work / "py")
    counts = {"ran": 0, "busy": 0}
    stop = threading.Event()

    def other():
        while not stop.is_set():
            counts["ran"] += 1
            try:
                sim.time
            except RuntimeError as e:
                assert "stepping" in str(e)
                counts["busy"] += 1
            time.sleep(0.001)

    t = threading.Thread(target=other)
    t.start()
    sim.step(30)
    stop.set()
    t.join()
    assert sim.step_count == 30
    assert counts["ran"] > 10 and counts["busy"] > 0


def test_ctrl_c_stops_a_step_loop_cleanly(work, python_sigint):
    toml, d, base = yade_packing_pair(work)
    d["stages"][0]["steps"] = 10 ** 7  # far more than the test waits for
    d["stages"][0].pop("unbalanced")
    sim = ballast.Simulation(ballast.Scene.from_dict(d, base_dir=base), out=work / "py")
    sim.step(1)
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    t0 = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        sim.step(10 ** 7)
    timer.join()
    assert time.perf_counter() - t0 < 5.0
    n = sim.step_count
    assert 1 < n < 10 ** 7 and not sim.finished
    # What is on disk is valid: the history so far, and a checkpoint of this step.
    assert read(work / "py" / "history.csv").decode() == sim.history_text
    again = ballast.Simulation.restart(work / "py" / "restart.ckpt", out=work / "again")
    assert again.step_count == n
    assert sim.step(3) == 3 and sim.step_count == n + 3  # the loop can go on
