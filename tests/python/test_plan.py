"""Planning through the Python API."""

from __future__ import annotations

import json
import math
import threading

import numpy as np
import pytest

import footplan

from conftest import SCENES, boxed_in_scene, corridor_scene

STATS_KEYS = {"nodes", "expanded", "paths", "mesh_lines", "planning_time_ms"}
#: Reported by the A* (and `optimal` by greedy) only.
ASTAR_STATS_KEYS = {"epsilon", "optimal"}
ROBOT_KEYS = {"foot_length", "foot_width", "stance_width", "arm_span", "arm_height", "max_step_length",
              "step_over_height", "step_over_width", "max_twist"}
KINDS = {"initial", "straight", "turning", "extended", "enhanced"}


def check_plan(p: footplan.Plan, scene: footplan.Scene, params: dict):
    """Invariants of every plan."""
    steps = p.footsteps
    assert p.status in {"found", "no_path", "budget_exhausted", "enclosed"}
    assert STATS_KEYS <= set(p.stats) <= STATS_KEYS | ASTAR_STATS_KEYS | {"method", "alternatives"}
    if p.planner == "humanlike":
        assert p.stats["method"] in {"tree", "guided", "astar"}
        # The A* at the end of the human-like chain reports its epsilon and optimality too.
        extra = ASTAR_STATS_KEYS if p.stats["method"] == "astar" else set()
        assert STATS_KEYS | {"method"} <= set(p.stats) - {"alternatives"} <= STATS_KEYS | {"method"} | extra
    # The chapter's tree counts its alternatives as section 5.6 does: at least those it lists.
    if p.stats.get("method") == "tree":
        assert p.stats["alternatives"] >= len(p.paths) >= min(p.stats["paths"], 4096)
    else:
        assert "alternatives" not in p.stats
    if not p.found:
        assert p.cost == 0
        return
    assert p.status in {"found", "budget_exhausted"}
    assert p.cost == sum(s.cost for s in steps)
    assert len(steps) >= 2 and len(p) == len(steps)
    assert all(s.kind in KINDS and s.foot in {"left", "right"} for s in steps)
    # The first two steps are the feet of the start stance.
    assert [s.kind for s in steps[:2]] == ["initial", "initial"]
    assert {s.foot for s in steps[:2]} == {"left", "right"}
    st = scene.start
    half = params["stance_width"] / 2.0
    for s in steps[:2]:
        side = 1.0 if s.foot == "left" else -1.0
        assert s.x == pytest.approx(st["x"] - side * half * math.sin(st["theta"]), abs=1e-9)
        assert s.y == pytest.approx(st["y"] + side * half * math.cos(st["theta"]), abs=1e-9)
        assert s.cost == 0
    assert all(s.kind != "initial" for s in steps[2:])
    # Every later step has its kind's cost and swing height (Table 1, section 4).
    costs = {"straight": 1, "turning": 2, "extended": 3, "enhanced": 4}
    for s in steps[2:]:
        assert s.cost == costs[s.kind]
        lift = params["enhanced_swing_height"] if s.kind == "enhanced" else params["normal_swing_height"]
        assert s.swing_height == pytest.approx(lift, abs=1e-12)
    # The final stance is the parallel normal stance at the goal.
    last = {s.foot: s for s in steps}
    left, right = last["left"], last["right"]
    mid = ((left.x + right.x) / 2.0, (left.y + right.y) / 2.0)
    goal = scene.goal
    assert math.hypot(mid[0] - goal["x"], mid[1] - goal["y"]) <= 0.02 + 1e-9
    assert abs(math.remainder(left.theta - right.theta, 2 * math.pi)) <= 1e-6
    assert math.hypot(left.x - right.x, left.y - right.y) == pytest.approx(params["stance_width"], abs=1e-6)
    if goal["theta"] is not None:
        assert abs(math.remainder(left.theta - goal["theta"], 2 * math.pi)) <= 1e-6
    # The chosen path is the cheapest alternative found.
    assert all(path["cost"] >= p.cost for path in p.paths)
    arr = p.footsteps_array()
    assert arr.shape == (len(steps), 3) and arr.dtype == np.float64
    np.testing.assert_array_equal(arr[:, 0], [s.x for s in steps])
    np.testing.assert_array_equal(arr[:, 2], [s.theta for s in steps])


def test_simple_plan(simple_scene, params):
    p = footplan.plan(simple_scene)
    assert p.found and p.status == "found" and p.planner == "humanlike"
    check_plan(p, simple_scene, params)
    assert len(p.footsteps) > 4
    assert p.stats["mesh_lines"] == 27
    assert p.stats["nodes"] >= 1 and p.stats["paths"] >= 1
    assert set(p.robot) == ROBOT_KEYS
    assert p.robot["stance_width"] == pytest.approx(params["stance_width"])
    assert sum(1 for path in p.paths if path["best"]) == 1
    assert all(set(path) == {"cost", "best", "waypoints"} for path in p.paths)
    best = next(path for path in p.paths if path["best"])
    assert best["cost"] == p.cost
    assert "Plan(found=True" in repr(p) and "Footstep(" in repr(p.footsteps[0])


def test_to_json_parses(simple_scene):
    p = footplan.plan(simple_scene, mesh_lines=3)
    doc = json.loads(p.to_json())
    assert doc["found"] is True and doc["cost"] == p.cost and doc["planner"] == p.planner
    assert len(doc["footsteps"]) == len(p.footsteps)
    assert set(doc["footsteps"][0]) == {"foot", "x", "y", "theta", "kind", "cost", "swing_height"}
    assert doc["stats"]["nodes"] == p.stats["nodes"]
    assert doc["paths"] == p.paths
    assert doc["robot"] == p.robot


@pytest.mark.parametrize("planner", ["humanlike", "astar", "greedy"])
def test_planners(simple_scene, params, planner):
    p = footplan.plan(simple_scene, planner=planner, mesh_lines=3)
    assert p.planner == planner
    check_plan(p, simple_scene, params)
    assert p.found


def test_exhaustive_matches_branch_and_bound(simple_scene):
    a = footplan.plan(simple_scene, mesh_lines=3, search="bnb")
    b = footplan.plan(simple_scene, mesh_lines=3, search="exhaustive")
    assert a.found and b.found and a.cost == b.cost


def test_step_over_uses_enhanced_steps(params):
    # A low, narrow bar across the corridor: type 1, stepped over.
    h = params["step_over_height"] * 0.5
    w = params["step_over_width"] * 0.5
    scene = footplan.Scene(start=(0, 0, 0), goal=(1.2, 0.0),
                           obstacles=[([[0.6, -3.0], [0.6 + w, -3.0], [0.6 + w, 3.0], [0.6, 3.0]], h)])
    assert scene.obstacle_types() == [1]
    p = footplan.plan(scene, mesh_lines=3)
    check_plan(p, scene, params)
    assert p.found
    enhanced = [s for s in p.footsteps if s.kind == "enhanced"]
    assert enhanced and all(s.swing_height == pytest.approx(params["enhanced_swing_height"]) for s in enhanced)


def test_no_path_when_walled_in(params):
    scene = boxed_in_scene()
    p = footplan.plan(scene, mesh_lines=3, max_nodes=20000)
    assert not p.found and p.status in {"no_path", "budget_exhausted", "enclosed"}
    check_plan(p, scene, params)


def test_budget(simple_scene):
    p = footplan.plan(simple_scene, max_nodes=1)
    assert p.status in {"budget_exhausted", "found"}
    p = footplan.plan(simple_scene, timeout_ms=1e-6)
    assert p.status in {"budget_exhausted", "found"}


def test_obstacle_types(robot, params):
    sq = [[2, 2], [3, 2], [3, 3], [2, 3]]
    scene = footplan.Scene(start=(0, 0), goal=(1, 0), obstacles=[
        (sq, params["step_over_height"]),
        ([[c[0] + 2, c[1]] for c in sq], (params["step_over_height"] + params["arm_height"]) / 2),
        ([[c[0] + 4, c[1]] for c in sq], params["arm_height"] + 0.1),
    ])
    assert scene.obstacle_types(robot) == [1, 2, 3]
    assert scene.obstacle_types() == [1, 2, 3]


def test_validate_for(robot):
    blocked = footplan.Scene(start=(0, 0), goal=(3, 0),
                             obstacles=[([[-0.1, -0.3], [0.1, -0.3], [0.1, 0.3], [-0.1, 0.3]], 0.3)])
    with pytest.raises(footplan.SceneError) as info:
        blocked.validate_for(robot)
    assert "start" in str(info.value)
    corridor_scene().validate_for()


def test_start_inside_obstacle_is_an_error():
    blocked = footplan.Scene(start=(0, 0), goal=(3, 0),
                             obstacles=[([[-0.1, -0.3], [0.1, -0.3], [0.1, 0.3], [-0.1, 0.3]], 0.3)])
    with pytest.raises(footplan.FootplanError):
        footplan.plan(blocked)


@pytest.mark.parametrize(
    "kwargs, exc",
    [
        (dict(planner="dijkstra"), footplan.PlanError),
        (dict(search="bfs"), footplan.PlanError),
        (dict(mesh_lines=0), footplan.PlanError),
        (dict(timeout_ms=-1.0), footplan.PlanError),
        (dict(timeout_ms=float("nan")), footplan.PlanError),
    ],
)
def test_bad_options(simple_scene, kwargs, exc):
    with pytest.raises(exc) as info:
        footplan.plan(simple_scene, **kwargs)
    assert "\n" not in str(info.value)
    assert isinstance(info.value, ValueError)


@pytest.mark.parametrize(
    "kwargs, fragment",
    [
        (dict(mesh_lines=-1), "mesh_lines must be a positive integer, got -1"),
        (dict(mesh_lines="27"), "mesh_lines must be an integer"),
        (dict(planner="dijkstra"), "planner must be one of 'humanlike', 'astar', 'greedy', got 'dijkstra'"),
        (dict(search="bfs"), "search must be one of 'bnb', 'exhaustive', got 'bfs'"),
        (dict(planner=3), "planner must be a string"),
        (dict(clearance="wide"), "clearance must be a number"),
        (dict(clearance=0.9), "clearance"),
        (dict(goal_tolerance=0.0), "goal_tolerance"),
        (dict(shortcut=1), "shortcut must be True or False"),
        (dict(merge_pivot=True), "unknown plan option 'merge_pivot' (expected one of planner, search"),
        # An integer past i64 is too large, not "not an integer"; its 51 digits are shortened.
        (dict(max_nodes=10**50), "max_nodes is too large (at most 9223372036854775807), got 100000000000000000…"
                                 "000000000000000000 (51 characters)"),
        (dict(max_nodes=2**64 - 1), "max_nodes is too large"),
        # Below i64 it is negative, not too large.
        (dict(max_nodes=-10**30), "max_nodes must be a positive integer, got -1000000000000000000000000000000"),
    ],
)
def test_option_errors_name_the_rule(simple_scene, kwargs, fragment):
    with pytest.raises(footplan.PlanError) as info:
        footplan.plan(simple_scene, **kwargs)
    assert fragment in str(info.value)


def test_defaults_are_the_cores(simple_scene):
    d = footplan.PLAN_DEFAULTS
    assert list(d) == ["planner", "search", "mesh_lines", "max_nodes", "timeout_ms", "clearance",
                       "goal_tolerance", "heading_tolerance", "shortcut", "merge_pivots", "widen", "fallback"]
    assert d["planner"] in footplan.CHOICES["planner"] and d["search"] in footplan.CHOICES["search"]
    # Every default, given explicitly, plans exactly as leaving it out (None: no limit).
    given = {k: v for k, v in d.items() if v is not None}
    assert footplan.plan(simple_scene, **given).footsteps == footplan.plan(simple_scene).footsteps
    none = {k: None for k in d}
    assert footplan.plan(simple_scene, **none).footsteps == footplan.plan(simple_scene).footsteps


def _random_rooms(n: int, seed: int):
    """Seeded random 4 m walks among 8 boxes of mixed heights (those the robot can stand in)."""
    import random

    rng = random.Random(seed)
    out = []
    while len(out) < n:
        obstacles = []
        for _ in range(8):
            cx, cy = rng.uniform(0.5, 3.5), rng.uniform(-1.2, 1.2)
            w, d, a = rng.uniform(0.05, 0.6), rng.uniform(0.05, 0.6), rng.uniform(-3.0, 3.0)
            c, s = math.cos(a), math.sin(a)
            corners = [[cx + c * x - s * y, cy + s * x + c * y]
                       for x, y in ((-w / 2, -d / 2), (w / 2, -d / 2), (w / 2, d / 2), (-w / 2, d / 2))]
            obstacles.append((corners, rng.choice([0.03, 0.2, 0.5, 1.5])))
        scene = footplan.Scene(start=(0, 0, 0), goal=(4.0, rng.uniform(-1, 1)), obstacles=obstacles)
        try:
            scene.validate_for()
        except footplan.SceneError:
            continue
        out.append(scene)
    return out


def test_shortcut_and_merging_reach_the_planner():
    rooms = _random_rooms(40, seed=1)
    base = [footplan.plan(s, mesh_lines=3) for s in rooms]
    plain = [footplan.plan(s, mesh_lines=3, shortcut=False) for s in rooms]
    unmerged = [footplan.plan(s, mesh_lines=3, merge_pivots=False) for s in rooms]
    # The shortcut pass only takes cheaper ways; off, the tree's best path stands.
    assert all(b.cost <= p.cost for b, p in zip(base, plain) if b.found and p.found)
    assert any(b.footsteps != p.footsteps for b, p in zip(base, plain))
    assert any(b.stats["nodes"] != u.stats["nodes"] for b, u in zip(base, unmerged))


def test_every_option_is_passed_on():
    scene = footplan.scenes.load("room20")
    base = footplan.plan(scene)
    wide = footplan.plan(scene, clearance=0.1)
    assert wide.found and wide.footsteps != base.footsteps
    loose = footplan.plan(scene, goal_tolerance=0.3)
    left, right = ({s.foot: s for s in loose.footsteps}[f] for f in ("left", "right"))
    mid = ((left.x + right.x) / 2, (left.y + right.y) / 2)
    assert math.hypot(mid[0] - scene.goal["x"], mid[1] - scene.goal["y"]) <= 0.3 + 1e-9
    assert footplan.plan(scene, mesh_lines=3).stats["mesh_lines"] == 3


def test_footsteps_table_keeps_the_foot(simple_scene):
    p = footplan.plan(simple_scene)
    t = p.footsteps_table()
    assert t.dtype.names == ("foot", "x", "y", "theta", "kind", "cost", "swing_height")
    assert len(t) == len(p)
    assert list(t["foot"]) == [s.foot for s in p.footsteps]
    assert list(t["kind"]) == [s.kind for s in p.footsteps]
    assert np.array_equal(np.stack([t["x"], t["y"], t["theta"]], axis=1), p.footsteps_array())
    assert int(t["cost"].sum()) == p.cost


def test_room20_plans(params):
    scene = footplan.Scene.load(SCENES / "room20.json")
    assert len(scene.obstacles) == 20
    p = footplan.plan(scene, mesh_lines=3)
    check_plan(p, scene, params)
    assert p.found and p.stats["paths"] >= 1
    # The straight line is blocked: the best path turns at pivots around obstacles, and the
    # planner evaluated more legs than the path has.
    best = next(a for a in p.paths if a["best"])
    assert len(best["waypoints"]) > 2
    assert p.stats["expanded"] > len(best["waypoints"])


def test_gil_released_while_planning(simple_scene):
    # Two threads plan concurrently; both finish with identical results.
    out = [None, None]

    def work(i):
        out[i] = footplan.plan(simple_scene, mesh_lines=3)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert out[0].cost == out[1].cost and out[0].found


def test_area_defaults_are_the_cores(robot):
    d = footplan.AREA_DEFAULTS
    assert list(d) == ["posture", "support", "size", "resolution", "foot_turn"]
    plain, explicit = footplan.stepping_area(robot), footplan.stepping_area(robot, **d)
    assert (plain.posture, plain.support) == (d["posture"], d["support"])
    assert np.array_equal(plain.classes, explicit.classes) and np.array_equal(plain.xs, explicit.xs)
    with pytest.raises(footplan.RobotError, match="posture must be one of 'normal', 'enhanced', got 'crouched'"):
        footplan.stepping_area(robot, posture="crouched")
