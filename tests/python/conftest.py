"""Shared fixtures of the Python test suite."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import settings

os.environ.setdefault("MPLBACKEND", "Agg")

# .ci/test selects "ci": the same examples on every run, so the gate judges the commit and a
# failure reproduces; without it each run draws fresh examples.
settings.register_profile("ci", derandomize=True)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "default"))

import footplan  # noqa: E402

REPO = Path(__file__).resolve().parents[2]
ASSETS = REPO / "assets"
SCENES = ASSETS / "scenes"
SAIKA3_URDF = ASSETS / "saika3.urdf"


@pytest.fixture(scope="session")
def robot() -> footplan.Robot:
    return footplan.Robot.saika3()


@pytest.fixture(scope="session")
def params(robot) -> dict:
    return robot.walking_params


def corridor_scene(with_box: bool = True) -> footplan.Scene:
    """A short walk with one tall box off to the side of the straight line."""
    obstacles = []
    if with_box:
        obstacles.append({"id": 1, "corners": [[0.8, 0.25], [1.1, 0.25], [1.1, 0.55], [0.8, 0.55]],
                          "height": 0.9})
    return footplan.Scene(start={"x": 0.0, "y": 0.0, "theta": 0.0}, goal={"x": 1.6, "y": 0.0},
                          obstacles=obstacles, name="corridor")


@pytest.fixture()
def simple_scene() -> footplan.Scene:
    return corridor_scene()


def bundled_scenes():
    return sorted(SCENES.glob("*.json"))


#: Four tall walls boxing the start in: no plan exists.
BOX_WALLS = [
    {"id": 1, "corners": [[-1.0, -1.0], [1.0, -1.0], [1.0, -0.8], [-1.0, -0.8]], "height": 2.0},
    {"id": 2, "corners": [[-1.0, 0.8], [1.0, 0.8], [1.0, 1.0], [-1.0, 1.0]], "height": 2.0},
    {"id": 3, "corners": [[-1.0, -0.8], [-0.8, -0.8], [-0.8, 0.8], [-1.0, 0.8]], "height": 2.0},
    {"id": 4, "corners": [[0.8, -0.8], [1.0, -0.8], [1.0, 0.8], [0.8, 0.8]], "height": 2.0},
]


def boxed_in_scene() -> footplan.Scene:
    return footplan.Scene(start=(0.0, 0.0, 0.0), goal=(3.0, 0.0, 0.0), obstacles=BOX_WALLS)
