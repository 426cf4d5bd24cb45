"""numpy for the module: the interpreter's own, else the one the build found.

The module is built for Debian's /usr/bin/python3, whose numpy is python3-numpy. Another interpreter
of the same version (pyenv's python3 first on PATH, say) loads the same extension but may have no
numpy: then the build's numpy is made importable (only numpy: a folder holding just a link to it is
appended to sys.path). An interpreter of another version cannot load the extension at all.
"""
import sys

try:
    import numpy  # noqa: F401
except ImportError:
    from ._build_info import NUMPY_PATH, PYTHON_VERSION

    if tuple(sys.version_info[:2]) != tuple(PYTHON_VERSION):
        raise ImportError(
            "ballast is built for Python %d.%d; this is %d.%d" % (PYTHON_VERSION + tuple(sys.version_info[:2]))
        ) from None
    if NUMPY_PATH not in sys.path:
        sys.path.append(NUMPY_PATH)
    try:
        import numpy  # noqa: F401
    except ImportError as e:
        raise ImportError("ballast needs numpy: apt-get install python3-numpy (scripts/install-deps.sh)") from e
