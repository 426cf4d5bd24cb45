"""Scenes from Python: every broken scene of the corpus is refused with the command line's message
(file, line, key), a dict is refused as its TOML would be, and to_toml writes what reads back the
same."""
import glob
import os

import pytest

import ballast
import scenes
from conftest import cli, source

CORPUS = sorted(glob.glob(source("tests", "corpus", "scene", "*.toml")))


def test_the_corpus_is_there():
    assert len(CORPUS) > 50


@pytest.mark.parametrize("path", CORPUS, ids=os.path.basename)
def test_broken_scene_message_is_the_command_lines(path, work):
    code, _, err = cli("run", path, "--out", work / "cli")
    assert code == 2, err
    assert err.startswith("ballast run: ")
    with pytest.raises(ballast.InputError) as e:
        ballast.Simulation(path, out=work / "py")
    assert "ballast run: " + str(e.value) + "\n" == err
    assert isinstance(e.value, ValueError)
    # The file and line the message names are attributes too.
    if e.value.line:
        assert str(e.value).startswith("%s:%d: " % (e.value.file, e.value.line))
    assert not (work / "py").exists()  # refused before any output


def test_a_dict_is_refused_as_its_toml():
    d = scenes.cube_bounce()
    d["materials"][1]["friction"] = 2.0
    text = ballast.to_toml(d)
    with pytest.raises(ballast.InputError) as e:
        ballast.Scene.from_dict(d, name="mine.toml")
    assert e.value.file == "mine.toml"
    assert text.splitlines()[e.value.line - 1].strip() == "friction = 2.0"
    assert str(e.value) == "mine.toml:%d: 'materials[1].friction': a friction angle in radians, in [0, pi/2)" % e.value.line
    with pytest.raises(ballast.InputError, match=r"'stages\[0\].tme': unknown key"):
        d = scenes.cube_bounce()
        d["stages"][0]["tme"] = 1.0
        ballast.Scene.from_dict(d)
    with pytest.raises(TypeError, match="cannot write"):
        ballast.to_toml({"simulation": {"dt": object()}})


def test_to_toml_writes_tables_arrays_and_exact_numbers():
    text = ballast.to_toml({"simulation": {"dt": 0.1 + 0.2, "gravity": (0, 0, -9.81)},
                            "stages": [{"name": "a b", "walls": {"plate": {"force": {"kind": "constant", "value": 1}}}}],
                            "output": {"columns": ["wall.plate.force"], "log": ""}, "weird key": True})
    assert "dt = 0.30000000000000004" in text
    assert "gravity = [0, 0, -9.81]" in text
    assert "[[stages]]\nname = \"a b\"" in text
    assert "[stages.walls.plate.force]\nkind = \"constant\"\nvalue = 1" in text
    assert "\"weird key\" = true" in text


def test_scene_of_a_file_and_of_its_dict_are_the_same():
    f = ballast.Scene.load(source("examples", "yade-packing.toml"))
    d = ballast.Scene.from_dict(scenes.yade_packing(), base_dir=source("examples"))
    assert f.stages == d.stages == ["settle", "load"]
    assert f.walls == d.walls and f.materials == d.materials == ["ballast", "steel"]
    assert f.columns == d.columns
    s = ballast.Scene.load(source("examples", "oedometer", "soft.toml"), seed=5, grains=20)
    assert ballast.oedometer_scene("soft").text == s.text  # the preset is the file
    assert ballast.oedometer_presets() == ["soft", "medium", "stiff"]
    with pytest.raises(ballast.InputError, match="unknown preset 'hard'"):
        ballast.oedometer_scene("hard")
