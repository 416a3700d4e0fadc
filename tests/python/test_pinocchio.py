"""Forward kinematics and centre of gravity agree with Pinocchio on the bundled URDF."""

from __future__ import annotations

import numpy as np
import pytest

from conftest import SAIKA3_URDF

pin = pytest.importorskip("pinocchio")

SAMPLES = 200
TOL = 1e-9


@pytest.fixture(scope="module")
def model():
    # footplan works in the URDF root (pelvis) frame. A free-flyer root joint left at the
    # identity keeps pinocchio's world frame on the pelvis while making the pelvis a real body:
    # with a fixed base pinocchio folds the root link into the universe and leaves its mass out
    # of computeTotalMass / centerOfMass.
    return pin.buildModelFromUrdf(str(SAIKA3_URDF), pin.JointModelFreeFlyer())


@pytest.fixture(scope="module")
def q_map(model, robot):
    """footplan's joint order -> pinocchio's q index, by joint name."""
    idx = []
    for name in robot.joint_names:
        assert model.existJointName(name), name
        joint = model.joints[model.getJointId(name)]
        assert joint.nq == 1, f"{name}: only 1-DoF joints are expected"
        idx.append(joint.idx_q)
    assert model.nq == len(idx) + 7  # the free-flyer's position + quaternion
    return np.asarray(idx)


def _samples(model, q_map, seed=7):
    rng = np.random.default_rng(seed)
    lo = model.lowerPositionLimit[q_map]
    hi = model.upperPositionLimit[q_map]
    assert np.all(np.isfinite(lo)) and np.all(np.isfinite(hi)) and np.all(hi >= lo)
    for _ in range(SAMPLES):
        yield lo + (hi - lo) * rng.random(len(q_map))


def _pin_q(model, q_map, q):
    qp = pin.neutral(model)  # free-flyer at the identity
    qp[q_map] = q
    return qp


def test_mass_matches(model, robot):
    assert robot.mass == pytest.approx(pin.computeTotalMass(model), abs=TOL)


def test_link_poses_match(model, robot, q_map):
    data = model.createData()
    frames = {}
    for link in robot.link_names:
        assert model.existFrame(link, pin.BODY), link
        frames[link] = model.getFrameId(link, pin.BODY)
    worst = 0.0
    for q in _samples(model, q_map):
        pin.forwardKinematics(model, data, _pin_q(model, q_map, q))
        pin.updateFramePlacements(model, data)
        ours = robot.forward_kinematics(q)
        for link, fid in frames.items():
            expected = data.oMf[fid].homogeneous
            worst = max(worst, float(np.max(np.abs(ours[link] - expected))))
            # link_pose must agree with the batch call
        np.testing.assert_allclose(robot.link_pose(robot.link_names[-1], q),
                                   data.oMf[frames[robot.link_names[-1]]].homogeneous, atol=TOL, rtol=0)
    assert worst <= TOL, f"largest deviation {worst:.3e}"


def test_center_of_mass_matches(model, robot, q_map):
    data = model.createData()
    worst = 0.0
    for q in _samples(model, q_map, seed=11):
        expected = pin.centerOfMass(model, data, _pin_q(model, q_map, q))
        worst = max(worst, float(np.max(np.abs(robot.center_of_mass(q) - expected))))
    assert worst <= TOL, f"largest deviation {worst:.3e}"
