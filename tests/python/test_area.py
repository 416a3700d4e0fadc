"""Stepping areas (Figs. 2 and 4): shapes, codes, key numbers, symmetry."""

from __future__ import annotations

import numpy as np
import pytest

import footplan

CODES = {footplan.STABLE_REACHABLE, footplan.JOINT_LIMITED, footplan.ON_OTHER_FOOT, footplan.UNSTABLE}


@pytest.fixture(scope="module")
def areas(robot):
    out = {}
    for posture in ("normal", "enhanced"):
        for support in ("left", "right"):
            out[posture, support] = footplan.stepping_area(robot, posture=posture, support=support)
    return out


def test_codes():
    assert (footplan.STABLE_REACHABLE, footplan.JOINT_LIMITED, footplan.ON_OTHER_FOOT, footplan.UNSTABLE) == (0, 1, 2, 3)


def test_shape_and_dtype(areas):
    a = areas["normal", "left"]
    assert a.posture == "normal" and a.support == "left"
    assert a.xs.dtype == np.float64 and a.ys.dtype == np.float64
    assert len(a.xs) == len(a.ys) == 41  # 0.4 m square, 0.01 m pitch
    assert a.classes.shape == (len(a.ys), len(a.xs))
    assert a.classes.dtype == np.int8
    assert a.usable.shape == a.classes.shape and a.usable.dtype == np.bool_
    assert set(np.unique(a.classes)) <= CODES
    np.testing.assert_allclose(np.diff(a.xs), 0.01, atol=1e-9)
    np.testing.assert_allclose(np.diff(a.ys), 0.01, atol=1e-9)


def test_all_classes_present_and_usable_is_stable(areas):
    a = areas["normal", "left"]
    present = set(np.unique(a.classes))
    assert {footplan.STABLE_REACHABLE, footplan.UNSTABLE} <= present
    assert np.all(a.classes[a.usable] == footplan.STABLE_REACHABLE)
    assert 0 < a.usable.sum() < a.usable.size


def test_key_numbers(areas):
    n = areas["normal", "left"]
    e = areas["enhanced", "left"]
    assert n.max_step_length == pytest.approx(0.17, abs=0.02)
    assert e.gap == pytest.approx(0.09, abs=0.02)
    assert e.max_step_length > n.max_step_length
    assert e.usable_area > n.usable_area
    cell = (n.xs[1] - n.xs[0]) * (n.ys[1] - n.ys[0])
    assert n.usable_area == pytest.approx(n.usable.sum() * cell, rel=0.05)
    assert n.lateral_range >= 0
    assert n.stance_width > n.foot_width > 0 and n.foot_length > n.foot_width


def test_left_right_symmetric(areas):
    for posture in ("normal", "enhanced"):
        left, right = areas[posture, "left"], areas[posture, "right"]
        np.testing.assert_allclose(left.xs, right.xs)
        np.testing.assert_allclose(left.ys, -right.ys[::-1], atol=1e-9)
        np.testing.assert_array_equal(left.classes, right.classes[::-1, :])
        np.testing.assert_array_equal(left.usable, right.usable[::-1, :])
        assert left.max_step_length == pytest.approx(right.max_step_length, abs=1e-9)
        assert left.gap == pytest.approx(right.gap, abs=1e-9)


def test_swing_side(areas):
    # Supported on the left, the right foot steps: the usable cells are on -y.
    assert np.all(areas["normal", "left"].ys[np.any(areas["normal", "left"].usable, axis=1)] < 0)
    assert np.all(areas["normal", "right"].ys[np.any(areas["normal", "right"].usable, axis=1)] > 0)


def test_default_robot_and_options():
    a = footplan.stepping_area(size=0.2, resolution=0.02)
    assert len(a.xs) == 11 and a.classes.shape == (11, 11)


@pytest.mark.parametrize(
    "kwargs",
    [dict(posture="crouched"), dict(support="middle"), dict(resolution=0.0), dict(size=-1.0),
     dict(resolution=float("nan"))],
)
def test_bad_options_raise(kwargs):
    with pytest.raises(footplan.RobotError):
        footplan.stepping_area(**kwargs)
