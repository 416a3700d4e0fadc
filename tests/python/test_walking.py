"""The walking pattern from Python: footplan.view.timed / Plan.timed, the footplan.timed/1
JSON, the numpy arrays, the whole-body legs and the CLI's ``footplan view``."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import footplan
from footplan import view as fv
from footplan import _core
from conftest import SCENES


@pytest.fixture(scope="module")
def room20():
    scene = footplan.Scene.load(SCENES / "room20.json")
    return scene, footplan.plan(scene)


@pytest.fixture(scope="module")
def walk(room20):
    scene, plan = room20
    return fv.timed(plan, scene)


def bar_scene():
    bar = {"id": 1, "corners": [[0.975, -0.5], [1.025, -0.5], [1.025, 0.5], [0.975, 0.5]], "height": 0.05}
    walls = [
        {"id": 2, "corners": [[0.0, 0.5], [2.0, 0.5], [2.0, 1.1], [0.0, 1.1]], "height": 1.0},
        {"id": 3, "corners": [[0.0, -1.1], [2.0, -1.1], [2.0, -0.5], [0.0, -0.5]], "height": 1.0},
    ]
    return footplan.Scene(start=(0.0, 0.0, 0.0), goal=(2.0, 0.0), obstacles=[bar, *walls])


def test_room20_checks_hold(walk):
    c = walk.checks
    assert c["zmp_excursions"] == 0 and c["sole_intersections"] == 0
    assert c["min_zmp_margin"] > 0.0
    assert c["samples"] == len(walk.arrays()["t"])


def test_plan_timed_method_matches_the_function(room20):
    scene, plan = room20
    assert fv.PLAN_TIMED
    a = plan.timed(scene).arrays()
    b = fv.timed(plan, scene).arrays()
    assert np.array_equal(a["com"], b["com"])


def test_json_is_versioned_and_consistent(walk):
    doc = json.loads(walk.to_json())
    assert doc["format"] == "footplan.timed/1"
    steps, phases, contacts = doc["steps"], doc["phases"], doc["contacts"]
    assert all(s["touch_down"] > s["lift_off"] for s in steps)
    for a, b in zip(phases, phases[1:]):
        assert a["t1"] == pytest.approx(b["t0"]) and a["kind"] != b["kind"]
    assert phases[-1]["t1"] == pytest.approx(doc["duration"])
    # Each contact ends when its foot next lifts off; a foot is never on two contacts at once.
    for foot in ("left", "right"):
        mine = [c for c in contacts if c["foot"] == foot]
        for a, b in zip(mine, mine[1:]):
            assert a["t_off"] <= b["t_on"]
    assert len(doc["samples"]["t"]) == doc["checks"]["samples"]
    assert "samples" not in json.loads(walk.to_json(samples=False))


def test_arrays_have_the_documented_shapes(walk):
    a = walk.arrays()
    n = len(a["t"])
    assert a["com"].shape == (n, 3) and a["zmp"].shape == (n, 2) and a["left"].shape == (n, 4)
    assert np.allclose(np.diff(a["t"]), walk.dt)
    # The ZMP is the cart-table ZMP of the CoM samples.
    f = a["com"][:, 2] / (9.80665 + a["com_acc"][:, 2])
    assert np.allclose(a["zmp"][:, 0], a["com"][:, 0] - f * a["com_acc"][:, 0], atol=1e-12)
    m = len(a["contact_foot"])
    assert a["contact_pose"].shape == (m, 3) and a["contact_time"].shape == (m, 2)


def test_whole_body_fk_gives_back_the_soles(walk, robot):
    wb = walk.whole_body()
    a = walk.arrays()
    q, pelvis = wb["q"], wb["pelvis"]
    assert q.shape == (len(a["t"]), len(robot.joint_names))
    for k in range(0, len(q), 97):
        x, y, z, yaw = pelvis[k]
        world = np.array([[np.cos(yaw), -np.sin(yaw), 0, x], [np.sin(yaw), np.cos(yaw), 0, y], [0, 0, 1, z], [0, 0, 0, 1]])
        for link, sole in (("l_foot", a["left"][k]), ("r_foot", a["right"][k])):
            foot = world @ robot.link_pose(link, q[k])
            # The sole centre is below the foot link (Saika-3: 0.015 m outward, 0.106 m down).
            assert foot[2, 3] - 0.106 == pytest.approx(sole[2], abs=1e-6)
            assert np.allclose(foot[:3, 2], [0, 0, 1], atol=1e-6), "the sole stays parallel to the floor"
    assert wb["max_sole_residual"] < 1e-6 and wb["max_com_residual"] < 1e-6


def test_step_over_clears_the_bar():
    scene = bar_scene()
    w = footplan.plan(scene).timed(scene)
    c = w.checks
    assert c["sole_intersections"] == 0 and c["zmp_excursions"] == 0
    assert c["min_sole_clearance"] >= 0.02 - 1e-9
    over = [s for s in w.steps if 1 in s["obstacles_under"]]
    assert len(over) == 2 and all(s["swing"]["type"] == "step_over" and s["swing"]["height"] >= 0.12 for s in over)


def test_bad_options_raise_walking_error(room20):
    scene, plan = room20
    with pytest.raises(_core.WalkingError, match="single_support"):
        fv.timed(plan, scene, single_support=-1.0)
    with pytest.raises(footplan.FootplanError, match="dt"):
        fv.timed(plan, scene, dt=0.0)


def test_a_walk_too_long_to_sample_is_refused(room20, tmp_path):
    # Hours of walking at 1 ms would fill gigabytes; the pattern refuses it before sampling,
    # as a WalkingError from Python and a one-line error with exit status 2 from the CLI.
    scene, plan = room20
    with pytest.raises(_core.WalkingError, match="samples"):
        fv.timed(plan, scene, dt=0.001, single_support=60.0, double_support=60.0)
    far = footplan.Scene(start=(0.0, 0.0, 0.0), goal=(20000.0, 0.0), obstacles=[])
    path = tmp_path / "far.json"
    path.write_text(far.to_json())
    r = subprocess.run([sys.executable, "-m", "footplan", "view", str(path), "-o", str(tmp_path / "v.html")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stderr
    assert r.stderr.count("\n") == 1 and "samples" in r.stderr, r.stderr


def test_plan_json_round_trip(room20):
    _, plan = room20
    back = fv.plan_from_json(plan.to_json())
    a, b = json.loads(back.to_json()), json.loads(plan.to_json())
    assert a["cost"] == b["cost"] and a["status"] == b["status"] and len(a["footsteps"]) == len(b["footsteps"])
    for fa, fb in zip(a["footsteps"], b["footsteps"]):
        assert fa["foot"] == fb["foot"] and fa["kind"] == fb["kind"]
        # serde_json parses floats to within an ulp or so.
        assert [fa[k] for k in "xy"] == pytest.approx([fb[k] for k in "xy"], abs=1e-12)
    with pytest.raises(footplan.FootplanError):
        fv.plan_from_json('{"found": true}')


@settings(max_examples=15, deadline=None)
@given(ss=st.floats(0.3, 2.0), ds=st.floats(0.05, 1.0), factor=st.floats(1.0, 3.0))
def test_any_durations_keep_the_zmp_inside(room20, ss, ds, factor):
    scene, plan = room20
    w = fv.timed(plan, scene, single_support=ss, double_support=ds, enhanced_factor=factor)
    steps = w.steps
    for s in steps:
        assert s["touch_down"] - s["lift_off"] == pytest.approx(ss * (factor if s["kind"] == "enhanced" else 1.0))
    assert w.checks["sole_intersections"] == 0
    assert w.checks["zmp_excursions"] == 0, w.checks


def run_cli(*args):
    return subprocess.run([sys.executable, "-m", "footplan", *map(str, args)], capture_output=True, text=True, timeout=600)


def test_cli_view_writes_html_and_contacts(tmp_path, room20):
    scene, plan = room20
    plan_file = tmp_path / "plan.json"
    plan_file.write_text(plan.to_json())
    out, contacts = tmp_path / "v.html", tmp_path / "c.json"
    r = run_cli("view", plan_file, "--scene", SCENES / "room20.json", "-o", out, "--json", contacts)
    assert r.returncode == 0, r.stderr
    assert out.read_text().startswith("<!DOCTYPE html>")
    assert json.loads(contacts.read_text())["format"] == "footplan.timed/1"
    bad = run_cli("view", tmp_path / "missing.json")
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and bad.stderr.startswith("footplan: error:")


def test_docs_worked_example_runs():
    # The LIPM loop of docs/walking.md, exactly as written there (it asserts its own result).
    import os
    import re

    from conftest import REPO

    text = (REPO / "docs" / "walking.md").read_text()
    block = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    cwd = os.getcwd()
    os.chdir(REPO)
    try:
        exec(compile(block, "docs/walking.md", "exec"), {})
    finally:
        os.chdir(cwd)


def test_the_view_module_is_callable(tmp_path, room20):
    import footplan.view

    scene, plan = room20
    out = footplan.view(plan, scene, tmp_path / "v.html")
    assert open(out, encoding="utf-8").read().startswith("<!DOCTYPE html>")
