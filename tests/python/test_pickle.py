"""Scene, Robot and Plan travel: pickle, copy.deepcopy, other processes, Plan.from_json."""

from __future__ import annotations

import copy
import json
import multiprocessing
import pickle

import pytest

import footplan

from conftest import SAIKA3_URDF, corridor_scene
from test_properties import scenes as random_scenes

from hypothesis import HealthCheck, given, settings


def _same_robot(a: footplan.Robot, b: footplan.Robot) -> bool:
    return (a.name, a.joint_names, a.link_names, a.mass, a.walking_params) == \
        (b.name, b.joint_names, b.link_names, b.mass, b.walking_params)


@pytest.mark.parametrize("make", [footplan.scenes.load("room20"), corridor_scene()], ids=["room20", "corridor"])
def test_scene_pickles_and_copies(make):
    for again in (pickle.loads(pickle.dumps(make)), copy.deepcopy(make), copy.copy(make)):
        assert again == make and again.to_json() == make.to_json()


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scene=random_scenes())
def test_random_scenes_pickle_exactly(scene):
    assert pickle.loads(pickle.dumps(scene)) == scene


def test_robots_pickle_by_source(tmp_path):
    bundled = footplan.Robot.saika3()
    reduced = bundled.__reduce__()
    assert reduced[0] == footplan.Robot.saika3 and reduced[1] == ()
    from_file = footplan.Robot.from_urdf(SAIKA3_URDF)  # with its sidecar beside it
    urdf = SAIKA3_URDF.read_text()
    from_text = footplan.Robot.from_urdf_str(urdf)  # no sidecar: other walking parameters
    for robot in (bundled, from_file, from_text):
        for again in (pickle.loads(pickle.dumps(robot)), copy.deepcopy(robot)):
            assert _same_robot(again, robot)
    assert _same_robot(from_file, bundled)
    assert from_text.walking_params != bundled.walking_params  # the sidecar travelled too
    # The URDF text travels, not the path: the copy needs no file.
    moved = tmp_path / "r.urdf"
    moved.write_text(urdf)
    data = pickle.dumps(footplan.Robot.from_urdf(moved))
    moved.unlink()
    assert _same_robot(pickle.loads(data), from_text)


def test_plans_pickle_copy_and_read_back():
    scene = footplan.scenes.load("room20")
    p = footplan.plan(scene)
    assert pickle.loads(pickle.dumps(p)) == p
    assert copy.deepcopy(p) == p
    assert footplan.Plan.from_json(p.to_json()) == p
    assert footplan.Plan.from_dict(json.loads(p.to_json())) == p
    assert p.to_dict() == json.loads(p.to_json())
    other = footplan.plan(scene, mesh_lines=3, clearance=0.1)
    assert other != p and pickle.loads(pickle.dumps(other)) == other


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(scene=random_scenes())
def test_random_plans_round_trip_exactly(scene):
    try:
        p = footplan.plan(scene, mesh_lines=3, max_nodes=5000)
    except footplan.SceneError:
        return  # a start or goal inside an obstacle
    assert footplan.Plan.from_json(p.to_json()) == p
    assert [s.x for s in pickle.loads(pickle.dumps(p)).footsteps] == [s.x for s in p.footsteps]


@pytest.mark.parametrize(
    "text, fragment",
    [
        ("{", "invalid plan JSON"),
        ("{}", "footsteps"),
        ('{"footsteps": [{"foot": "left"}]}', "footsteps[0]: missing field `x`"),
    ],
)
def test_bad_plan_json(text, fragment):
    with pytest.raises(footplan.FootplanError) as info:
        footplan.Plan.from_json(text)
    assert fragment in str(info.value) and "\n" not in str(info.value)


def _plan_cost(args):
    scene, robot = args
    return footplan.plan(scene, robot, mesh_lines=3).cost


def test_objects_cross_process_boundaries():
    # A fresh interpreter ("spawn") receives the scene and the robot by pickle.
    scene = footplan.scenes.load("fig13_room")
    robot = footplan.Robot.from_urdf(SAIKA3_URDF)
    with multiprocessing.get_context("spawn").Pool(1) as pool:
        cost = pool.map(_plan_cost, [(scene, robot)])[0]
    assert cost == footplan.plan(scene, robot, mesh_lines=3).cost
