"""Robot loading, properties, kinematics entry points and error reporting."""

from __future__ import annotations

import math

import numpy as np
import pytest

import footplan

from conftest import SAIKA3_URDF

EXPECTED_PARAMS = {
    "foot_length", "foot_width", "stance_width", "arm_span", "arm_height", "max_step_length",
    "lateral_range", "max_twist", "extended_step_length", "enhanced_reach", "step_over_height",
    "step_over_width", "normal_swing_height", "enhanced_swing_height",
}


def test_saika3_properties(robot):
    assert robot.name == "saika3"
    assert len(robot.joint_names) == 12
    assert len(set(robot.joint_names)) == 12
    assert robot.link_names[0] == "pelvis"
    assert len(robot.link_names) >= 13
    assert robot.mass > 1.0
    assert "Robot(" in repr(robot)


def test_saika3_is_cached():
    a = footplan.Robot.saika3()
    b = footplan.Robot.saika3()
    assert a.walking_params == b.walking_params


def test_from_urdf_file_matches_bundled(robot):
    r = footplan.Robot.from_urdf(str(SAIKA3_URDF))
    assert r.joint_names == robot.joint_names
    assert r.link_names == robot.link_names
    assert r.mass == pytest.approx(robot.mass, abs=1e-12)
    q = np.linspace(-0.2, 0.2, len(r.joint_names))
    np.testing.assert_allclose(r.center_of_mass(q), robot.center_of_mass(q), atol=1e-12)
    assert footplan.Robot.from_urdf(SAIKA3_URDF).name == r.name  # PathLike


def test_walking_params(params):
    assert set(params) == EXPECTED_PARAMS
    assert all(isinstance(v, float) and math.isfinite(v) for v in params.values())
    assert params["max_step_length"] == pytest.approx(0.17, abs=0.02)
    assert params["step_over_width"] == pytest.approx(0.09, abs=0.02)
    assert params["stance_width"] > params["foot_width"]
    assert params["enhanced_reach"] > params["max_step_length"]


def test_link_pose_shapes_and_rigidity(robot):
    q = np.zeros(len(robot.joint_names))
    root = robot.link_pose("pelvis", q)
    assert root.shape == (4, 4) and root.dtype == np.float64
    np.testing.assert_allclose(root, np.eye(4), atol=1e-12)
    for link in robot.link_names:
        t = robot.link_pose(link, q)
        r = t[:3, :3]
        np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-12)
        np.testing.assert_allclose(t[3], [0, 0, 0, 1], atol=0)
    left = robot.link_pose("l_foot", q)
    right = robot.link_pose("r_foot", q)
    assert left[1, 3] > 0 > right[1, 3]  # left foot on +y
    assert left[2, 3] < 0  # feet below the pelvis


def test_forward_kinematics_matches_link_pose(robot):
    q = np.full(len(robot.joint_names), 0.1)
    fk = robot.forward_kinematics(q)
    assert list(fk) == robot.link_names
    for link in robot.link_names[:: max(1, len(robot.link_names) // 5)]:
        np.testing.assert_array_equal(fk[link], robot.link_pose(link, q))


def test_center_of_mass(robot):
    c = robot.center_of_mass([0.0] * len(robot.joint_names))
    assert c.shape == (3,) and c.dtype == np.float64
    assert abs(c[1]) < 1e-6  # the model is left-right symmetric


def test_joint_vector_accepts_lists_tuples_and_int_arrays(robot):
    n = len(robot.joint_names)
    a = robot.center_of_mass(np.zeros(n, dtype=np.int64))
    b = robot.center_of_mass(tuple([0.0] * n))
    np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("bad", [[], [0.0] * 11, [0.0] * 13])
def test_wrong_joint_vector_length_raises(robot, bad):
    with pytest.raises(footplan.RobotError) as info:
        robot.center_of_mass(bad)
    assert "\n" not in str(info.value)
    with pytest.raises(footplan.RobotError):
        robot.link_pose("pelvis", bad)


def test_non_finite_joint_vector_raises(robot):
    q = [0.0] * len(robot.joint_names)
    q[2] = float("nan")
    with pytest.raises(footplan.RobotError):
        robot.center_of_mass(q)
    q[2] = float("inf")
    with pytest.raises(footplan.RobotError):
        robot.forward_kinematics(q)


@pytest.mark.parametrize("q", ["abc", [["a"]], {"q": 1}, None])
def test_a_joint_vector_that_is_no_numbers_raises_robot_error(robot, q):
    # Not numpy's bare ValueError: the library's error, saying what was expected and given.
    for call in (robot.forward_kinematics, robot.center_of_mass, lambda q: robot.link_pose(robot.link_names[0], q)):
        with pytest.raises(footplan.RobotError, match="q must be a 1-D sequence of joint positions"):
            call(q)


def test_unknown_link_raises(robot):
    with pytest.raises(footplan.RobotError) as info:
        robot.link_pose("no_such_link", [0.0] * len(robot.joint_names))
    assert "no_such_link" in str(info.value)


def _expect_robot_error(urdf: str, fragment: str):
    with pytest.raises(footplan.RobotError) as info:
        footplan.Robot.from_urdf_str(urdf)
    message = str(info.value)
    assert fragment in message, message
    assert "\n" not in message
    assert isinstance(info.value, ValueError)
    assert isinstance(info.value, footplan.FootplanError)


LINK = '<link name="{n}"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>'


def test_bad_urdfs_raise_robot_error():
    _expect_robot_error("not xml at all", "malformed URDF")
    _expect_robot_error('<robot name="r"></robot>', "r")
    two = LINK.format(n="a") + LINK.format(n="a")
    _expect_robot_error(f'<robot name="r">{two}</robot>', "duplicate link name 'a'")
    joint = ('<joint name="j" type="revolute"><parent link="a"/><child link="ghost"/>'
             '<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>')
    _expect_robot_error(f'<robot name="r">{LINK.format(n="a")}{joint}</robot>', "ghost")
    negative = ('<link name="b"><inertial><mass value="-1"/>'
                '<inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>')
    _expect_robot_error(f'<robot name="r">{LINK.format(n="a")}{negative}'
                        '<joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>'
                        '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>', "link 'b' has invalid mass")
    # Valid trees that are not bipeds (a massless link is a frame, as in Pinocchio).
    nomass = '<link name="b"/>'
    _expect_robot_error(f'<robot name="r">{LINK.format(n="a")}{nomass}'
                        '<joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>'
                        '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint></robot>',
                        "not a biped: found 1 leg chains (b)")
    _expect_robot_error(f'<robot name="r">{LINK.format(n="a")}</robot>', "not a biped: found 0 leg chains")


def test_missing_urdf_file_raises_with_path(tmp_path):
    missing = tmp_path / "missing.urdf"
    with pytest.raises(footplan.RobotError) as info:
        footplan.Robot.from_urdf(missing)
    assert str(missing) in str(info.value)


def test_bad_sidecar_raises(robot):
    urdf = SAIKA3_URDF.read_text()
    with pytest.raises(footplan.RobotError):
        footplan.Robot.from_urdf_str(urdf, "{ not json")
