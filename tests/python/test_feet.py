"""Starting from the feet (issue 10, item 3): scenes with two sole poses and a first foot, from
Python and the command line, and replanning from the middle of a plan."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest
from hypothesis import given, settings, strategies as st

import footplan


def stance_after(steps, k):
    """The two sole poses after the first `k` footsteps, as (x, y, theta) tuples."""
    feet = {}
    for s in steps[:k]:
        feet[s.foot] = (s.x, s.y, s.theta)
    return feet["left"], feet["right"]


def test_feet_in_the_constructor_and_with_feet_agree():
    a = footplan.Scene(start={"left": (0.17, 0.08, 0.0), "right": {"x": 0.0, "y": -0.08, "theta": 0.0},
                              "first_swing": "right"}, goal=(3, 0))
    b = footplan.Scene(start=(0, 0), goal=(3, 0)).with_feet((0.17, 0.08, 0.0), (0.0, -0.08, 0.0), "right")
    assert a == b
    assert a.feet == {"left": {"x": 0.17, "y": 0.08, "theta": 0.0},
                      "right": {"x": 0.0, "y": -0.08, "theta": 0.0}, "first_swing": "right"}
    assert a.start["x"] == pytest.approx(0.085)
    assert footplan.Scene.from_json(a.to_json()) == a
    assert footplan.Scene(start=(0, 0), goal=(3, 0)).feet is None
    assert repr(a) == ("Scene(name=None, start={'left': (0.17, 0.08, 0), 'right': (0, -0.08, 0), "
                       "'first_swing': 'right'}, goal=(3, 0, None), obstacles=0)")


def test_bad_feet_are_scene_errors_naming_the_field():
    with pytest.raises(footplan.SceneError, match=r"start\.first_swing"):
        footplan.Scene(start=(0, 0), goal=(3, 0)).with_feet((0, 0.08, 0), (0, -0.08, 0), "both")
    with pytest.raises(footplan.SceneError, match=r"start\.right\.theta: missing required field"):
        footplan.Scene(start={"left": (0, 0.08, 0), "right": (0, -0.08)}, goal=(3, 0))
    split = footplan.Scene(start=(0, 0), goal=(3, 0)).with_feet((0.9, 0.08, 0), (0, -0.08, 0))
    with pytest.raises(footplan.SceneError, match="not a stance the robot can stand in"):
        footplan.plan(split)


def test_replanning_from_the_middle_of_a_plan_continues_it():
    scene = footplan.scenes.load("room20")
    whole = footplan.plan(scene)
    k = len(whole.footsteps) // 2
    left, right = stance_after(whole.footsteps, k)
    nxt = whole.footsteps[k].foot
    again = scene.with_feet(left, right, nxt)
    rest = footplan.plan(again)
    assert rest.found
    assert rest.footsteps[0].kind == rest.footsteps[1].kind == "initial"
    assert (rest.footsteps[0].x, rest.footsteps[0].y) == pytest.approx(left[:2], abs=1e-12)
    assert rest.footsteps[2].foot == nxt
    last = rest.footsteps[-1]
    goal = scene.goal
    mid = [(rest.footsteps[-1].x + rest.footsteps[-2].x) / 2, (rest.footsteps[-1].y + rest.footsteps[-2].y) / 2]
    assert mid == pytest.approx([goal["x"], goal["y"]], abs=0.02 + 1e-9)
    assert last.kind != "initial"


def test_the_command_line_plans_from_feet_and_honours_a_heading_tolerance(tmp_path):
    f = tmp_path / "feet.json"
    f.write_text(footplan.Scene(start=(0, 0), goal=(2, 0, 1.2)).with_feet((0.1, 0.08, 0), (0, -0.08, 0), "right")
                 .to_json())
    run = lambda *a: subprocess.run([sys.executable, "-m", "footplan", *map(str, a)], capture_output=True, text=True)
    strict = run("plan", f, "--json")
    loose = run("plan", f, "--json", "--heading-tolerance", 0.5)
    assert strict.returncode == 0 and loose.returncode == 0, strict.stderr + loose.stderr
    s, l = json.loads(strict.stdout), json.loads(loose.stdout)
    assert s["footsteps"][2]["foot"] == l["footsteps"][2]["foot"] == "right"
    assert l["cost"] < s["cost"]
    bad = run("plan", f, "--heading-tolerance", -1)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1


@settings(max_examples=20, deadline=None)
@given(k=st.integers(min_value=3, max_value=40))
def test_replanning_from_any_stance_of_fig13_is_legal(k):
    scene = footplan.scenes.load("fig13_room")
    whole = footplan.plan(scene)
    k = min(k, len(whole.footsteps) - 1)
    left, right = stance_after(whole.footsteps, k)
    rest = footplan.plan(scene.with_feet(left, right, whole.footsteps[k].foot))
    assert rest.found and rest.footsteps[2].foot == whole.footsteps[k].foot
    assert rest.cost == sum(s.cost for s in rest.footsteps)
