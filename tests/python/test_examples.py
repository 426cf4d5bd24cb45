"""The scripts of examples/python run as a user runs them, and say what they should; the YADE-style
oedometer is the soft preset key for key, and its miniature writes the command line's bytes."""
import importlib.util
import re
import subprocess
import sys

import numpy as np
import pytest

import ballast
from conftest import SANITIZED, cli, read, source
from test_runs import RUN_FILES, mini_oedometer


def script(name, *args, cwd):
    r = subprocess.run([sys.executable, source("examples", "python", name)] + [str(a) for a in args], cwd=cwd,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


def load_example(name):
    spec = importlib.util.spec_from_file_location(name, source("examples", "python", name + ".py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_cube_bounce(work):
    out = script("cube_bounce.py", cwd=work)
    contact, theory = map(float, re.search(r"contact time\s+(\S+) s \(pi sqrt\(m / \(kn A\)\) = (\S+) s", out).groups())
    assert contact == pytest.approx(theory, abs=2 * 20 * 2e-7)  # sampled every 20 steps
    impact, rebound = map(float, re.search(r"impact speed\s+(\S+) m/s, rebound speed (\S+) m/s", out).groups())
    assert rebound == pytest.approx(impact, rel=0.02)
    code, _, err = cli("run", source("examples", "cube-bounce.toml"), "--out", work / "cli")
    assert code == 0, err
    for f in ("history.csv", "final.txt"):
        assert read(work / "cube-bounce-py" / f) == read(work / "cli" / f)


def test_yade_style_oedometer_is_the_soft_preset(work):
    oed = load_example("oedometer_yade_style")
    d = oed.scene()
    assert d["grains"]["fill"][0]["count"] == 400 and d["report"]["peak_force"] == 1.5e6
    assert d["walls"][2]["mass"] == 11.026990214100174  # the preset's digits (docs/oedometer.md)
    assert d["simulation"]["gravity"][2] == -49.050000000000004
    grains = 40 if SANITIZED else None  # placement of 400 grains takes ~10 s under the sanitizers
    a = ballast.Simulation(ballast.Scene.from_dict(d, grains=grains), out=work / "a")
    b = ballast.Simulation(ballast.oedometer_scene("soft", grains=grains), out=work / "b")
    for s in (a, b):
        s.step(200)
    assert a.history_text == b.history_text
    assert np.array_equal(a.positions, b.positions) and np.array_equal(a.orientations, b.orientations)
    assert np.array_equal(a.velocities, b.velocities)
    assert a.materials == b.materials  # ks = kn x 1e-5 and the plate's mass computed as the preset's digits
    assert len(a.walls) == len(b.walls)
    for wa, wb in zip(a.walls, b.walls):
        assert list(wa) == list(wb) and all(np.array_equal(wa[k], wb[k]) for k in wa)


def test_yade_style_oedometer_miniature_writes_the_command_lines_bytes(work):
    out = script("oedometer_yade_style.py", "--quick", "--out", work / "py", cwd=work)
    assert "stage loading" in out and "peak u" in out
    assert ("Fig. 4:" in out) or ("no plot" in out)
    code, _, err = cli("oedometer", "--config", mini_oedometer(work / "mini.toml"), "--out", work / "cli")
    assert code == 0, err
    for f in RUN_FILES:
        assert read(work / "cli" / f) == read(work / "py" / f), f


def test_shape_library_statistics(work):
    out = script("shape_library_stats.py", "--count", 40, "--seed", 5, "--out", work / "lib", cwd=work)
    assert "ShapeLibrary(40 grains, seed 5)" in out
    share = float(re.search(r"sieve size in 37.5-50 mm: (\S+) %", out).group(1))
    lib = ballast.ShapeLibrary.load(work / "lib" / "grains.lib")
    sieve = 1e3 * lib.statistics()["sieve"]
    assert share == pytest.approx(100 * np.mean((sieve >= 37.5) & (sieve <= 50)), abs=0.05)
    mean = float(re.search(r"^equivalent_diameter\s+(\S+)", out, re.M).group(1))
    assert mean == pytest.approx(lib.summary()["equivalent_diameter"]["mean"], rel=1e-4)
