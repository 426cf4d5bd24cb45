"""What the Python tests share: where the sources and the built executable are (set by ctest,
tests/python/CMakeLists.txt), the command line run as a user would, and small scenes."""
import os
import signal
import subprocess

import pytest

SOURCE = os.environ.get("BALLAST_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
EXE = os.environ.get("BALLAST_EXE", os.path.join(SOURCE, "build", "release", "apps", "ballast"))
# Under the sanitizers everything runs ~10 times slower: long runs are shortened there.
SANITIZED = os.environ.get("BALLAST_SANITIZED", "") == "1"


def source(*parts):
    return os.path.join(SOURCE, *parts)


def cli(*args, cwd=None):
    """Runs the ballast executable; returns (exit code, stdout, stderr)."""
    r = subprocess.run([EXE] + [a if isinstance(a, str) else os.fspath(a) if isinstance(a, os.PathLike) else str(a) for a in args], cwd=cwd, capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def read(path):
    with open(path, "rb") as f:
        return f.read()


@pytest.fixture
def work(tmp_path):
    return tmp_path


@pytest.fixture
def python_sigint():
    """Python's own SIGINT handler, whatever the process inherited (a shell starts background jobs with
    SIGINT ignored, and Python then installs none)."""
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)
