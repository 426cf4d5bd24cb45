"""Shape libraries from Python: the same grains and file bytes as `ballast shapes`, statistics that are
the grains' own values, summaries that are the arrays' mean and sample sd, and refusals."""
import json
import math

import numpy as np
import pytest

import ballast
from conftest import cli, read


def test_library_file_is_the_command_lines_byte_for_byte(work):
    lib = ballast.ShapeLibrary.generate(count=6, seed=7, scale_x=(0.03, 0.06))
    lib.save(work / "py.lib")
    code, _, err = cli("shapes", "--count", 6, "--seed", 7, "--scale-x", 0.03, 0.06, "--out", work / "cli.lib",
                       "--stats-json", work / "cli.json")
    assert code == 0, err
    assert read(work / "py.lib") == read(work / "cli.lib")
    # Read back: the same shapes, bit for bit.
    back = ballast.ShapeLibrary.load(work / "cli.lib")
    assert len(back) == 6 and back.seed == 7
    assert back.params["scale_x"] == (0.03, 0.06) and back.params["scale_y"] == (0.03, 0.045)
    for i in range(6):
        assert np.array_equal(back[i].shape.vertices, lib[i].shape.vertices)
    # The summary is the command's --stats-json, number for number.
    stats = json.load(open(work / "cli.json"))["statistics"]
    summary = lib.summary()
    assert list(summary) == list(stats)
    for name, s in stats.items():
        for k in ("mean", "sd", "min", "max"):
            assert summary[name][k] == s[k], (name, k)


def test_statistics_are_the_grains_values():
    lib = ballast.ShapeLibrary.generate(count=8, seed=3)
    st = lib.statistics()
    assert list(st) == ["vertices", "faces", "edges", "volume", "equivalent_diameter", "extent_long",
                        "extent_intermediate", "extent_short", "elongation", "flatness", "sieve", "cell_volume"]
    assert all(isinstance(v, np.ndarray) and v.shape == (8,) for v in st.values())
    for i in range(8):
        g = lib[i]
        assert st["vertices"][i] == g.shape.vertex_count
        assert st["faces"][i] == g.shape.face_count
        assert st["edges"][i] == g.shape.edge_count
        assert st["vertices"][i] - st["edges"][i] + st["faces"][i] == 2  # Euler
        assert st["volume"][i] == pytest.approx(g.shape.volume, rel=1e-14)
        assert st["cell_volume"][i] == g.cell_volume
        # The scaled cell: its volume is the unscaled one times sx sy sz.
        assert st["volume"][i] == pytest.approx(g.cell_volume * np.prod(g.scale), rel=1e-12)
        assert np.all((g.scale >= 0.03) & (g.scale <= 0.045))
        # Principal frame: centroid at the origin, inertia diagonal.
        assert np.allclose(g.shape.centroid, 0, atol=1e-15)
        off = g.inertia - np.diag(np.diag(g.inertia))
        assert np.abs(off).max() <= 1e-12 * np.abs(g.inertia).max()
        # Widths along the principal axes.
        w = np.ptp(g.shape.vertices, axis=0)
        assert sorted(w, reverse=True) == pytest.approx([st["extent_long"][i], st["extent_intermediate"][i],
                                                         st["extent_short"][i]], rel=1e-14)
    assert st["equivalent_diameter"] == pytest.approx((6 * st["volume"] / math.pi) ** (1 / 3), rel=1e-14)
    assert st["elongation"] == pytest.approx(st["extent_intermediate"] / st["extent_long"], rel=1e-14)
    s = lib.summary()
    v = st["equivalent_diameter"]
    assert s["equivalent_diameter"]["count"] == 8
    assert s["equivalent_diameter"]["mean"] == pytest.approx(v.mean(), rel=1e-14)
    assert s["equivalent_diameter"]["sd"] == pytest.approx(v.std(ddof=1), rel=1e-12)
    assert (s["sieve"]["min"], s["sieve"]["max"]) == (st["sieve"].min(), st["sieve"].max())


def test_grain_i_does_not_depend_on_the_library_size():
    small = ballast.ShapeLibrary.generate(count=2, seed=11)
    large = ballast.ShapeLibrary.generate(count=5, seed=11)
    assert np.array_equal(small[1].shape.vertices, large[1].shape.vertices)
    assert np.array_equal(large[-1].shape.vertices, large[4].shape.vertices)
    with pytest.raises(IndexError):
        large[5]


def test_bad_parameters_and_files(work):
    with pytest.raises(ballast.InputError, match="l_?min"):
        ballast.ShapeLibrary.generate(count=3, lmin=-1)
    with pytest.raises(ballast.InputError, match="scale"):
        ballast.ShapeLibrary.generate(count=3, scale=(0.05, 0.03))
    with pytest.raises(ballast.InputError, match="count"):
        ballast.ShapeLibrary.generate(count=0)
    (work / "bad.lib").write_text("ballast-shape-library 1\ngenerator voronoi-c0\nseed x\n")
    with pytest.raises(ballast.InputError) as e:
        ballast.ShapeLibrary.load(work / "bad.lib")
    assert e.value.file.endswith("bad.lib") and e.value.line == 3
    assert str(e.value).startswith(str(work / "bad.lib") + ":3: ")
    with pytest.raises(ballast.OutputError):
        ballast.ShapeLibrary.generate(count=1).save(work / "no" / "such" / "folder" / "x.lib")
