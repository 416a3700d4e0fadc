"""Property tests: random scenes never crash the planner, and every plan is consistent."""

from __future__ import annotations

import json
import math

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import footplan

from test_plan import check_plan


@st.composite
def boxes(draw):
    cx = draw(st.floats(-0.5, 3.5))
    cy = draw(st.floats(-1.5, 1.5))
    w = draw(st.floats(0.02, 0.8))
    d = draw(st.floats(0.02, 0.8))
    a = draw(st.floats(-math.pi, math.pi))
    h = draw(st.sampled_from([0.03, 0.06, 0.2, 0.5, 1.5]))
    c, s = math.cos(a), math.sin(a)
    corners = [[cx + c * x - s * y, cy + s * x + c * y] for x, y in
               ((-w / 2, -d / 2), (w / 2, -d / 2), (w / 2, d / 2), (-w / 2, d / 2))]
    return corners, h


@st.composite
def scenes(draw):
    start = (draw(st.floats(-0.3, 0.3)), draw(st.floats(-0.3, 0.3)), draw(st.floats(-math.pi, math.pi)))
    goal_theta = draw(st.one_of(st.none(), st.floats(-math.pi, math.pi)))
    goal = (draw(st.floats(1.0, 3.0)), draw(st.floats(-1.0, 1.0)), goal_theta)
    obstacles = draw(st.lists(boxes(), max_size=6))
    return footplan.Scene(start=start, goal=goal, obstacles=obstacles)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scene=scenes(), planner=st.sampled_from(["humanlike", "astar", "greedy"]),
       mesh_lines=st.sampled_from([3, 27]))
def test_random_scenes_never_crash(params, scene, planner, mesh_lines):
    try:
        p = footplan.plan(scene, planner=planner, mesh_lines=mesh_lines, max_nodes=5000, timeout_ms=5000)
    except footplan.SceneError:
        return  # e.g. the start stance overlaps a random box: a reported error, not a crash
    check_plan(p, scene, params)
    doc = json.loads(p.to_json())
    assert doc["cost"] == p.cost and doc["found"] == p.found and len(doc["footsteps"]) == len(p.footsteps)


@settings(max_examples=40, deadline=None)
@given(scene=scenes())
def test_scene_json_round_trip(scene):
    again = footplan.Scene.from_json(scene.to_json())
    assert again == scene
    assert footplan.Scene(start=again.start, goal=again.goal, obstacles=again.obstacles) == scene


@settings(max_examples=60, deadline=None)
@given(text=st.text(max_size=200))
def test_random_text_is_rejected_cleanly(text):
    try:
        footplan.Scene.from_json(text)
    except footplan.SceneError as e:
        assert "\n" not in str(e)
