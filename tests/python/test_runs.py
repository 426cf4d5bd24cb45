"""Whole runs from Python as the commands make them (the oedometer, a scene), their run folders read
into numpy arrays and dicts, and the same refusals as the commands."""
import math
import os
import signal
import threading
import time

import numpy as np
import pytest

import ballast
from conftest import cli, read, source

RUN_FILES = ("history.csv", "final.txt", "load_displacement.csv", "stress_volume.csv")


def mini_oedometer(path):
    """The soft preset shrunk to 12 grains and short stages, the vibration 2 ms at 1 kHz (as
    tests/apps/mini_oedometer.hpp)."""
    s = open(source("examples", "oedometer", "soft.toml")).read()
    for a, b in [("count = 400", "count = 12"), ("height = 1.0 }", "height = 0.25 }"), ("time = 3.0\n", "time = 0.01\n"),
                 ("min_time = 0.25", "min_time = 0.005"), ("remove_above = 0.18", "remove_above = 0.1"),
                 ("time = 1.0\n", "time = 0.002\n"), ("min_time = 0.02", "min_time = 0.001"),
                 ("time = 1.4\n", "time = 0.004\n"), ("min_time = 0.42", "min_time = 0.003"),
                 ("frequency = 50, duration = 0.4,", "frequency = 1000, duration = 0.002,"),
                 ("frequency = 50, duration = 0.4,", "frequency = 1000, duration = 0.002,"), ("time = 0.5\n", "time = 0.004\n"),
                 ("times = [0.25]", "times = [0.002]"), ("amplitude = 1499750.0", "amplitude = 1750.0"),
                 ("duration = 0.5,", "duration = 0.004,"), ("points = 2500", "points = 100"),
                 ("peak_force = 1.5e6", "peak_force = 2000.0")]:
        assert a in s, a
        s = s.replace(a, b, 1)
    path.write_text(s)
    return path


def test_oedometer_gives_the_commands_bytes_and_its_curves_as_arrays(work):
    config = mini_oedometer(work / "mini.toml")
    code, _, err = cli("oedometer", "--config", config, "--out", work / "cli", "--threads", 2)
    assert code == 0, err
    run = ballast.oedometer(config=config, out=work / "py", threads=2)
    for f in RUN_FILES:
        assert read(work / "cli" / f) == read(work / "py" / f), f
    c = run.curves
    assert set(c) == {"t", "F", "u", "plate_reaction", "sigma", "V_over_V0", "V_over_V0_paper"}
    n = len(c["t"])
    assert n > 50 and all(v.shape == (n,) for v in c.values())
    assert c["t"][0] >= 0 and np.all(np.diff(c["t"]) > 0)
    # F is the plate's half sine from the 250 N surcharge to 2 kN over the 4 ms stage, applied at the
    # time a step begins (a sample is taken after it: dt = 4.3e-6 s earlier).
    t = c["t"] - 4.3e-6
    expected = np.where(t <= 0.004, 250.0 + 1750.0 * np.sin(math.pi * t / 0.004), 250.0)
    assert -c["F"] == pytest.approx(expected, rel=1e-8)
    assert c["sigma"] == pytest.approx(-c["F"] / (math.pi * 0.15 ** 2), rel=1e-9)
    # V/V0 over the plate's height at the start of loading; the paper's over the 150 mm specimen.
    s = run.summary
    assert 0.05 < s["h0"] < 0.1  # the miniature is trimmed at 0.1 m
    assert c["V_over_V0"] == pytest.approx((s["h0"] + c["u"]) / s["h0"], rel=1e-9)
    assert c["V_over_V0"][0] == pytest.approx(1.0, abs=1e-4)
    assert c["V_over_V0_paper"] == pytest.approx((0.15 + c["u"]) / 0.15, rel=1e-9)
    assert (s["preset"], s["seed"], s["grains_placed"]) == ("soft", 1, 12)
    assert s["peak_displacement"] == pytest.approx(c["u"].min(), rel=1e-9)
    assert s["residual_displacement"] == pytest.approx(c["u"][-1], rel=1e-9)
    assert [p["name"] for p in s["phases"]] == ["deposition", "settling", "vibration", "loading"]
    h = run.history
    assert h["stage"][-1] == 3 and h["step"][-1] == s["steps"]
    assert "loading" in run.log
    # The same scene stepped through a Simulation writes the same run folder.
    sim = ballast.Simulation(config, out=work / "sim", threads=2)
    sim.add_callback(lambda s: None, every=500)
    sim.run()
    for f in RUN_FILES:
        assert read(work / "cli" / f) == read(work / "sim" / f), f
    assert ballast.read_run(work / "sim").summary["unloading_stiffness"] == s["unloading_stiffness"]


def test_no_vibration_is_the_commands(work):
    config = mini_oedometer(work / "mini.toml")
    code, _, err = cli("oedometer", "--config", config, "--out", work / "cli", "--no-vibration")
    assert code == 0, err
    run = ballast.oedometer(config=config, out=work / "py", no_vibration=True)
    for f in RUN_FILES:
        assert read(work / "cli" / f) == read(work / "py" / f), f
    assert [p["name"] for p in run.summary["phases"]] == ["deposition", "settling", "loading"]
    assert run.summary["settlement_at_100kN"] is None  # the miniature's peak is 2 kN
    assert ballast.Scene.load(config, no_vibration=True).stages == ["deposition", "settling", "loading"]
    assert ballast.oedometer_scene("soft").stages == ["deposition", "settling", "vibration", "loading"]
    assert ballast.oedometer_scene("soft", no_vibration=True).stages == ["deposition", "settling", "loading"]


def test_refusals_are_the_commands(work):
    old = work / "old.toml"
    old.write_text("preset = \"soft\"\ngrains = 12\n")
    code, _, err = cli("oedometer", "--config", old, "--out", work / "cli")
    assert code == 2
    with pytest.raises(ballast.InputError) as e:
        ballast.oedometer(config=old, out=work / "py")
    assert err == "ballast oedometer: " + str(e.value) + "\n"
    assert "former config" in str(e.value)
    code, _, err = cli("run", work / "missing.toml")
    with pytest.raises(ballast.InputError) as e:
        ballast.run_scene(work / "missing.toml")
    assert code == 2 and err == "ballast run: " + str(e.value) + "\n"
    with pytest.raises(ballast.OutputError):
        ballast.run_scene(source("examples", "cube-bounce.toml"), out="/proc/ballast-cannot-write-here")
    assert issubclass(ballast.OutputError, OSError)
    with pytest.raises(ValueError, match="give one"):
        ballast.oedometer(preset="soft", config=old)


def test_ctrl_c_during_a_whole_run_writes_the_checkpoint(work, python_sigint):
    text = open(source("examples", "yade-packing.toml")).read().replace('"../data/', '"%s/' % source("data"))
    text = text.replace("steps = 1500\nunbalanced = 0.05", "steps = 10000000\nunbalanced = 1e-9")
    (work / "long.toml").write_text(text)
    timer = threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    t0 = time.perf_counter()
    with pytest.raises(KeyboardInterrupt, match="checkpoint written to"):
        ballast.run_scene(work / "long.toml", out=work / "out")
    timer.join()
    assert time.perf_counter() - t0 < 30
    assert os.path.getsize(work / "out" / "restart.ckpt") > 100000
    assert "interrupted at step" in ballast.read_run(work / "out").log
    # Python's own handler is back: the next Ctrl-C interrupts Python code.
    threading.Timer(0.2, os.kill, (os.getpid(), signal.SIGINT)).start()
    with pytest.raises(KeyboardInterrupt):
        time.sleep(5)


def test_read_csv_names_the_bad_line(work):
    p = work / "h.csv"
    p.write_text("a,b\n1,2\n3\n")
    with pytest.raises(ValueError, match=r"h.csv:3: 1 fields, the header has 2"):
        ballast.read_csv(p)
    p.write_text("a,b\n1,2\n\n3,nan\n")
    d = ballast.read_csv(p)
    assert d["a"].tolist() == [1, 3] and d["b"][0] == 2 and np.isnan(d["b"][1])
    with pytest.raises(FileNotFoundError):
        ballast.read_run(work / "nothing")
