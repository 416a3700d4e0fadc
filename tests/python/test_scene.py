"""Scenes: constructor, JSON parsing, files, round trips and error reporting."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

import footplan

from conftest import SCENES, bundled_scenes

SQUARE = [[1.0, 0.2], [1.3, 0.2], [1.3, 0.5], [1.0, 0.5]]
TEXT = json.dumps({
    "name": "one box",
    "start": {"x": 0.0, "y": 0.0, "theta": 0.1},
    "goal": {"x": 4.0, "y": 2.5},
    "obstacles": [{"id": 3, "corners": SQUARE, "height": 0.08}],
})


def test_from_json_fields():
    s = footplan.Scene.from_json(TEXT)
    assert s.name == "one box"
    assert s.start == {"x": 0.0, "y": 0.0, "theta": 0.1}
    assert s.goal == {"x": 4.0, "y": 2.5, "theta": None}
    assert len(s) == 1
    (o,) = s.obstacles
    assert o["id"] == 3 and o["height"] == 0.08
    assert o["corners"] == SQUARE


def test_a_none_heading_through_json_is_no_heading():
    # json.dumps writes None as null: the scene has no goal heading, and plans.
    text = json.dumps({"start": {"x": 0, "y": 0, "theta": None}, "goal": {"x": 2, "y": 0.5, "theta": None},
                       "obstacles": []})
    s = footplan.Scene.from_json(text)
    assert s.goal["theta"] is None and s.start["theta"] == 0.0
    assert footplan.plan(s).found
    with pytest.raises(footplan.SceneError, match="goal.theta: expected a number"):
        footplan.Scene.from_json(text.replace('"theta": null}, "obstacles"', '"theta": "north"}, "obstacles"'))


def test_constructor_matches_json():
    a = footplan.Scene.from_json(TEXT)
    b = footplan.Scene(start=(0.0, 0.0, 0.1), goal=(4.0, 2.5),
                       obstacles=[{"id": 3, "corners": SQUARE, "height": 0.08}], name="one box")
    c = footplan.Scene(start={"x": 0, "y": 0, "theta": 0.1}, goal={"x": 4, "y": 2.5},
                       obstacles=[(3, np.array(SQUARE), np.float64(0.08))], name="one box")
    assert a == b == c
    assert not (a == "not a scene")


def test_constructor_defaults_and_auto_ids():
    s = footplan.Scene(start=(0, 0), goal=(1, 0))
    assert s.obstacles == [] and s.name is None and s.start["theta"] == 0.0
    s = footplan.Scene(start=(0, 0), goal=(3, 0, math.pi / 2),
                       obstacles=[(SQUARE, 0.5), {"id": 1, "corners": [[2, 2], [3, 2], [3, 3], [2, 3]], "height": 1}])
    assert [o["id"] for o in s.obstacles] == [2, 1]
    assert s.goal["theta"] == pytest.approx(math.pi / 2)


def test_clockwise_corners_are_normalised():
    s = footplan.Scene(start=(0, 0), goal=(3, 0), obstacles=[(list(reversed(SQUARE)), 0.5)])
    c = np.asarray(s.obstacles[0]["corners"])
    x, y = c[:, 0], c[:, 1]
    signed = 0.5 * np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y)
    assert signed > 0


def test_round_trip(tmp_path):
    s = footplan.Scene.from_json(TEXT)
    again = footplan.Scene.from_json(s.to_json())
    assert again == s
    f = tmp_path / "scene.json"
    f.write_text(s.to_json())
    assert footplan.Scene.load(str(f)) == s
    assert footplan.Scene.load(f) == s  # os.PathLike works too
    assert json.loads(s.to_json())["obstacles"][0]["id"] == 3


@pytest.mark.parametrize("path", bundled_scenes(), ids=lambda p: p.name)
def test_bundled_scenes_load_and_round_trip(path):
    s = footplan.Scene.load(path)
    assert footplan.Scene.from_json(s.to_json()) == s


@pytest.mark.parametrize(
    "text, fragment",
    [
        ("", "empty"),
        ("   ", "empty"),
        ("{", "invalid scene JSON"),
        ("[1, 2]", "expected an object"),
        ('{"start": {"x": 0, "y": 0}, "obstacles": []}', "goal"),
        ('{"start": {"x": 0, "y": 0}, "goal": {"x": 1, "y": 0}, "obstacles": [], "extra": 1}', "unknown field"),
        ('{"start": {"x": "a", "y": 0}, "goal": {"x": 1, "y": 0}, "obstacles": []}', "start.x"),
        ('{"start": {"x": 0, "y": 0}, "goal": {"x": 1, "y": 0}, "obstacles": [{"id": 7, "corners": [[2,0],[3,0],[3,1]], "height": 1}]}',
         "invalid scene: obstacles[0] (id 7).corners: expected 4 corners, got 3"),
        ('{"start": {"x": 0, "y": 0}, "goal": {"x": 1, "y": 0}, "obstacles": [{"id": 1, "corners": [[0,0],[1,1],[1,0],[0,1]], "height": 1}]}',
         "self-intersecting"),
        ('{"start": {"x": 0, "y": 0}, "goal": {"x": 1, "y": 0}, "obstacles": [{"id": 1, "corners": [[2,0],[3,0],[3,1],[2,1]], "height": 0}]}',
         "height"),
        ('{"start": {"x": 0, "y": 0}, "goal": {"x": 1, "y": 0}, "obstacles": [{"id": 1, "corners": [[2,0],[3,0],[3,1],[2,1]], "height": 1},'
         '{"id": 1, "corners": [[5,0],[6,0],[6,1],[5,1]], "height": 1}]}', "duplicate obstacle id 1"),
    ],
)
def test_malformed_json_raises_scene_error(text, fragment):
    with pytest.raises(footplan.SceneError) as info:
        footplan.Scene.from_json(text)
    message = str(info.value)
    assert fragment in message
    assert "\n" not in message
    assert isinstance(info.value, footplan.FootplanError)
    assert isinstance(info.value, ValueError)


@pytest.mark.parametrize(
    "kwargs, fragment",
    [
        (dict(start=(float("nan"), 0.0), goal=(1, 0)), "start.x"),
        (dict(start=(0, 0), goal=(1, float("inf"))), "goal.y"),
        (dict(start="nowhere", goal=(1, 0)), "start"),
        (dict(start={"x": 0, "y": None}, goal=(1, 0)), "start.y"),
        (dict(start=(0, 0), goal=(1, 0), obstacles=[{"corners": SQUARE}]), "height"),
        (dict(start=(0, 0), goal=(1, 0), obstacles=[{"corners": SQUARE, "height": 1, "colour": "red"}]), "unknown field"),
        (dict(start=(0, 0), goal=(1, 0), obstacles=[(0, SQUARE, 1.0)]), "positive integer"),
        (dict(start=(0, 0), goal=(1, 0), obstacles=[(SQUARE, object())]), "obstacles[0]"),
    ],
)
def test_constructor_errors(kwargs, fragment):
    with pytest.raises(footplan.SceneError, match=None) as info:
        footplan.Scene(**kwargs)
    assert fragment in str(info.value)


def test_load_missing_file_names_path(tmp_path):
    missing = tmp_path / "nope.json"
    with pytest.raises(footplan.SceneError) as info:
        footplan.Scene.load(missing)
    assert str(missing) in str(info.value)


def test_scene_files_exist():
    # The README's first command plans this scene.
    assert (SCENES / "room20.json").is_file()


def test_getters_feed_the_constructor():
    s = footplan.Scene.from_json(TEXT)
    assert s.goal["theta"] is None
    again = footplan.Scene(start=s.start, goal=s.goal, obstacles=s.obstacles, name=s.name)
    assert again == s
    no_ids = [{"id": None, "corners": o["corners"], "height": o["height"]} for o in s.obstacles]
    assert footplan.Scene(start=s.start, goal=s.goal, obstacles=no_ids).obstacles[0]["id"] == 1


def test_bundled_scenes_by_name_from_any_folder(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    names = footplan.scenes.names()
    assert "room20" in names and names == sorted(names)
    room = footplan.scenes.load("room20")
    assert len(room) == 20
    assert footplan.scenes.resolve("room20") == footplan.scenes.path("room20")
    with pytest.raises(footplan.SceneError) as info:
        footplan.scenes.load("room21")
    assert "room20" in str(info.value)  # the message lists the bundled names


def test_a_file_wins_over_a_bundled_name(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "room20").write_text(footplan.scenes.load("fig13_room").to_json())
    assert footplan.scenes.resolve("room20") == Path("room20")


def test_repr_is_readable():
    r = repr(footplan.scenes.load("room20"))
    assert r.startswith("Scene(name='20-obstacle room") and "Some(" not in r
    assert "name=None" in repr(footplan.Scene(start=(0, 0), goal=(1, 0)))


@pytest.mark.parametrize("name, fragment", [("\ud800", "name: not valid Unicode text"), (5, "name: expected a string")])
def test_a_name_that_is_no_text_is_a_scene_error(name, fragment):
    # A lone surrogate once escaped as UnicodeEncodeError, a number as TypeError.
    with pytest.raises(footplan.SceneError, match=fragment):
        footplan.Scene(start=(0, 0), goal=(1, 0), name=name)
    assert footplan.Scene(start=(0, 0), goal=(1, 0), name="caf\u00e9").name == "caf\u00e9"


def test_a_value_that_contains_itself_is_a_scene_error_not_a_crash():
    loop = []
    loop.append(loop)
    with pytest.raises(footplan.SceneError, match="nested deeper than 128 levels"):
        footplan.Scene(start=loop, goal=(3, 0.5))
    deep = [0.0, 0.0]
    for _ in range(20_000):
        deep = [deep]
    with pytest.raises(footplan.SceneError, match="nested deeper"):
        footplan.Scene(start=(0, 0), goal=(3, 0.5), obstacles=deep)
    plan = {}
    plan["footsteps"] = plan
    with pytest.raises(footplan.FootplanError, match="nested deeper"):
        footplan.Plan.from_dict(plan)
