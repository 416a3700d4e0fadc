"""Every humanoid of example-robot-data (installed by the `test` extra) loads in footplan:
forward kinematics and centre of mass equal Pinocchio's, the walking parameters are
plausible, and a 3 m walk around one box plans and passes check_plan. Quadrupeds and arms
are refused as not bipeds."""

from __future__ import annotations

import glob
import json
import os
import sys
from pathlib import Path

import numpy as np
import pytest

import footplan
from test_plan import check_plan

pin = pytest.importorskip("pinocchio")

HUMANOIDS = [
    "talos_data/robots/talos_reduced.urdf",
    "talos_data/robots/talos_full_v2_box.urdf",
    "talos_data/robots/talos_full_v2.urdf",
    "g1_description/urdf/g1_29dof_rev_1_0.urdf",
    "romeo_description/urdf/romeo.urdf",
    "icub_description/robots/icub_reduced.urdf",
]
NOT_BIPEDS = [
    "go2_description/urdf/go2.urdf",
    "solo_description/robots/solo.urdf",
    "anymal_b_simple_description/robots/anymal.urdf",
    "panda_description/urdf/panda.urdf",
    "ur_description/urdf/ur5_robot.urdf",
]
SIMPLE = "simple_humanoid_description/urdf/simple_humanoid.urdf"
SIMPLE_SOLE = Path(__file__).resolve().parents[1] / "data" / "robots" / "simple_humanoid.footplan.json"
SAMPLES = 50
TOL = 1e-6


def _data_dir() -> Path | None:
    env = os.environ.get("EXAMPLE_ROBOT_DATA_DIR")
    if env:
        return Path(env)
    for base in [sys.prefix, *sys.path]:
        for pattern in ("share/example-robot-data/robots", "cmeel.prefix/share/example-robot-data/robots"):
            for d in glob.glob(os.path.join(base, pattern)):
                if os.path.isdir(d):
                    return Path(d)
    return None


DATA = _data_dir()


def _load(name: str) -> footplan.Robot:
    if name == SIMPLE:
        # No foot geometry (the sole comes from a sidecar) and limits its own SRDF contradicts.
        return footplan.Robot.from_urdf(str(DATA / name), sidecar=SIMPLE_SOLE, joint_limits="ignore")
    return footplan.Robot.from_urdf(str(DATA / name))
needs_data = pytest.mark.skipif(DATA is None, reason="example-robot-data is not installed (pip install '.[test]')")


@needs_data
@pytest.mark.parametrize("name", HUMANOIDS + [SIMPLE])
def test_kinematics_match_pinocchio(name):
    path = str(DATA / name)
    robot = _load(name)
    # A free flyer at the identity keeps the root link a body of its own (see test_pinocchio).
    model = pin.buildModelFromUrdf(path, pin.JointModelFreeFlyer())
    data = model.createData()
    idx = []
    for j in robot.joint_names:
        joint = model.joints[model.getJointId(j)]
        assert joint.nq == 1, j
        idx.append(joint.idx_q)
    idx = np.asarray(idx)
    assert robot.mass == pytest.approx(pin.computeTotalMass(model), abs=TOL)
    lo, hi = model.lowerPositionLimit[idx], model.upperPositionLimit[idx]
    lo, hi = np.where(np.isfinite(lo), lo, -np.pi), np.where(np.isfinite(hi), hi, np.pi)
    rng = np.random.default_rng(3)
    frames = {l: model.getFrameId(l, pin.BODY) for l in robot.link_names if model.existFrame(l, pin.BODY)}
    assert len(frames) >= len(robot.joint_names)
    worst_fk = worst_com = 0.0
    for _ in range(SAMPLES):
        q = lo + (hi - lo) * rng.random(len(idx))
        qp = pin.neutral(model)
        qp[idx] = q
        pin.forwardKinematics(model, data, qp)
        pin.updateFramePlacements(model, data)
        ours = robot.forward_kinematics(q)
        for link, fid in frames.items():
            worst_fk = max(worst_fk, float(np.max(np.abs(ours[link] - data.oMf[fid].homogeneous))))
        com = pin.centerOfMass(model, data, qp)
        worst_com = max(worst_com, float(np.max(np.abs(robot.center_of_mass(q) - com))))
    assert worst_fk <= TOL and worst_com <= TOL, (worst_fk, worst_com)


@needs_data
@pytest.mark.parametrize("name", HUMANOIDS + [SIMPLE])
def test_walks_three_metres_around_a_box(name):
    robot = _load(name)
    p = robot.walking_params
    assert p["max_step_length"] > 0 and p["stance_width"] > p["foot_width"]
    assert 1e-3 < p["max_twist"] <= np.pi
    box = {"corners": [[1.35, -0.15], [1.65, -0.15], [1.65, 0.15], [1.35, 0.15]], "height": 1.5}
    scene = footplan.Scene(start={"x": 0.0, "y": 0.0, "theta": 0.0}, goal={"x": 3.0, "y": 0.0, "theta": 0.0},
                           obstacles=[box])
    plan = footplan.plan(scene, robot)
    assert plan.found, plan.status
    check_plan(plan, scene, p)


@needs_data
@pytest.mark.parametrize("name", ["talos_data/robots/talos_reduced.urdf", "g1_description/urdf/g1_29dof_rev_1_0.urdf",
                                  "romeo_description/urdf/romeo.urdf", "icub_description/robots/icub_reduced.urdf"])
def test_walk_gets_whole_body_joint_angles_within_limits(name, tmp_path):
    # The bundled room20 walked by each robot: the timed pattern gets leg angles for every
    # sample. iCub's ankle range is short, so it walks with the lower lift its sidecar names
    # (docs/walking.md): at the default 5 cm it is refused, naming the ankle joint.
    sidecar = None
    if name.startswith("icub"):
        sidecar = tmp_path / "icub.footplan.json"
        sidecar.write_text(json.dumps({"swing_height": {"normal": 0.03, "enhanced": 0.08}}))
    robot = footplan.Robot.from_urdf(str(DATA / name), sidecar=sidecar)
    scene = footplan.scenes.load("room20")
    plan = footplan.plan(scene, robot)
    assert plan.found, plan.status
    walk = plan.timed(scene, robot=robot)
    assert walk.checks["zmp_excursions"] == 0
    q = walk.whole_body()
    assert q is not None
    if sidecar is not None:
        default = footplan.Robot.from_urdf(str(DATA / name))
        with pytest.raises(footplan.WalkingError, match="ankle_pitch"):
            footplan.plan(scene, default).timed(scene, robot=default).whole_body()


@needs_data
def test_simple_humanoid_needs_its_sole_and_its_limits_named():
    # Its feet have no geometry at all: the sole must come from a sidecar ...
    with pytest.raises(footplan.FootplanError, match="give the sole in a sidecar"):
        footplan.Robot.from_urdf(str(DATA / SIMPLE))
    # ... and with one its limits forbid standing: the ankle pitch only bends one way
    # ([0, 2.618]), which its own half-sitting pose (-0.419 rad) contradicts.
    with pytest.raises(footplan.FootplanError, match='cannot balance.*ANKLE_P.*joint_limits "ignore"'):
        footplan.Robot.from_urdf_str((DATA / SIMPLE).read_text(), SIMPLE_SOLE.read_text())
    robot = _load(SIMPLE)
    assert robot.joint_limits == "ignore"
    assert footplan.Robot.from_urdf(str(DATA / HUMANOIDS[0])).joint_limits == "urdf"
    # Pickling keeps the choice.
    import pickle

    assert pickle.loads(pickle.dumps(robot)).joint_limits == "ignore"
    with pytest.raises(footplan.FootplanError, match="joint limits must be 'urdf' or 'ignore', not 'off'"):
        footplan.Robot.from_urdf(str(DATA / SIMPLE), sidecar=SIMPLE_SOLE, joint_limits="off")


@needs_data
def test_simple_humanoid_plans_from_the_command_line(tmp_path):
    from test_cli import run

    scene = tmp_path / "box.json"
    scene.write_text(json.dumps({
        "start": {"x": 0, "y": 0, "theta": 0}, "goal": {"x": 3, "y": 0, "theta": 0},
        "obstacles": [{"corners": [[1.35, -0.15], [1.65, -0.15], [1.65, 0.15], [1.35, 0.15]], "height": 1.5}]}))
    urdf = str(DATA / SIMPLE)
    r = run("plan", str(scene), "--robot", urdf, "--sidecar", str(SIMPLE_SOLE), "--json")
    assert r.returncode == 2 and 'joint_limits "ignore"' in r.stderr, r.stderr
    r = run("plan", str(scene), "--robot", urdf, "--sidecar", str(SIMPLE_SOLE), "--joint-limits", "ignore", "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["found"] is True


@needs_data
@pytest.mark.parametrize("name", NOT_BIPEDS)
def test_quadrupeds_and_arms_are_not_bipeds(name):
    with pytest.raises(footplan.FootplanError, match="not a biped: found"):
        footplan.Robot.from_urdf(str(DATA / name))
