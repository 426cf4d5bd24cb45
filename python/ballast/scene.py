"""Scenes from Python dicts and lists: the dict is written as TOML and read by the scene reader.

So a dict means exactly what the same TOML file means (docs/scene-format.md: the same keys, defaults
and checks), and a mistake gets the reader's message, 'key.path' included; its line is a line of
to_toml(d), which the run folder keeps as scene.toml. Numbers are written so that they read back to
the same bits (repr of a float is its shortest exact form), so a dict and its TOML twin give the same
run, bit for bit.
"""
import json
import math
import numbers
import os
import re

_BARE = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(k):
    if not isinstance(k, str):
        raise TypeError("scene keys are strings, got %r" % (k,))
    return k if _BARE.match(k) else json.dumps(k)


def _is_table(v):
    return isinstance(v, dict)


def _is_table_array(v):
    return isinstance(v, (list, tuple)) and len(v) > 0 and all(isinstance(x, dict) for x in v)


def _value(v, where):
    if hasattr(v, "tolist") and not isinstance(v, (str, bytes)):  # numpy arrays and scalars
        v = v.tolist()
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, numbers.Integral):
        return str(int(v))
    if isinstance(v, numbers.Real):
        x = float(v)
        if math.isnan(x):
            return "nan"
        if math.isinf(x):
            return "inf" if x > 0 else "-inf"
        return repr(x)
    if isinstance(v, (str, os.PathLike)):
        return json.dumps(os.fspath(v))  # JSON's escapes are TOML's
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x, where) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join("%s = %s" % (_key(k), _value(x, where + "." + str(k))) for k, x in v.items()) + " }"
    raise TypeError("'%s': cannot write %s in a scene" % (where, type(v).__name__))


def _table(lines, path, d, array_element):
    if path:
        lines.append("")
        lines.append(("[[%s]]" if array_element else "[%s]") % ".".join(_key(p) for p in path))
    for k, v in d.items():
        if not _is_table(v) and not _is_table_array(v):
            lines.append("%s = %s" % (_key(k), _value(v, ".".join(path + [k]))))
    for k, v in d.items():
        if _is_table(v):
            _table(lines, path + [k], v, False)
    for k, v in d.items():
        if _is_table_array(v):
            for e in v:
                _table(lines, path + [k], e, True)


def to_toml(scene):
    """The TOML text of a scene given as dicts and lists (tables, arrays of tables, values)."""
    if not isinstance(scene, dict):
        raise TypeError("a scene is a dict, got %s" % type(scene).__name__)
    lines = ["# A scene built in Python (ballast.to_toml)"]
    _table(lines, [], scene, False)
    return "\n".join(lines) + "\n"


def from_dict(scene, name="scene.toml", base_dir=None, seed=None, grains=None):
    """A Scene from dicts and lists; relative paths in it start from base_dir (default: the current
    folder). `name` is the file name its messages and its run folder's log use."""
    from ._ballast import Scene

    base = os.getcwd() if base_dir is None else os.fspath(base_dir)
    return Scene.parse(to_toml(scene), name=name, base_dir=base, seed=seed, grains=grains)
