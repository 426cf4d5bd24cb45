"""`python3 -c "import ballast"` as a user types it after the build: each interpreter the build wrote
ballast.pth for (Debian's python3, and the python3 on PATH when it is another one of the same version)
imports this build's package without PYTHONPATH and runs the cube bounce."""
import os
import subprocess

import pytest

from conftest import source

PYTHONS = [p for p in os.environ.get("BALLAST_PTH_PYTHONS", "").split(":") if p]


@pytest.mark.skipif(not PYTHONS, reason="this build writes no ballast.pth (BALLAST_PYTHON_PTH off: sanitizer builds)")
@pytest.mark.parametrize("python", PYTHONS)
def test_the_interpreters_import_this_build(python, tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LD_PRELOAD")}
    r = subprocess.run([python, "-c", "import ballast; print(ballast.__version__); print(ballast.__file__)"],
                       cwd=tmp_path, env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    version, path = r.stdout.split()
    assert version == os.environ["BALLAST_VERSION"]
    assert os.path.dirname(path) == os.path.join(os.environ["BALLAST_PYTHON_PACKAGE_ROOT"], "ballast")
    r = subprocess.run([python, source("examples", "python", "cube_bounce.py"), "out"], cwd=tmp_path, env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "contact time" in r.stdout
