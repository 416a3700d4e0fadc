"""Regenerates the README pictures: ``python docs/img/make_images.py`` (needs footplan[plot])."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

import footplan  # noqa: E402
from footplan import plot  # noqa: E402

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]


def stepping_areas() -> None:
    robot = footplan.Robot.saika3()
    fig, (a, b) = plt.subplots(1, 2, figsize=(14, 6.5))
    plot.stepping_area(footplan.stepping_area(robot, posture="normal"), ax=a, legend=False)
    plot.stepping_area(footplan.stepping_area(robot, posture="enhanced"), ax=b)
    fig.tight_layout()
    fig.savefig(HERE / "stepping_areas.png", dpi=90, bbox_inches="tight")
    plt.close(fig)


def room() -> None:
    scene = footplan.Scene.load(ROOT / "assets" / "scenes" / "room20.json")
    result = footplan.plan(scene, mesh_lines=27)
    fig, ax = plt.subplots(figsize=(10, 8))
    plot.plan(result, scene, ax=ax)
    fig.savefig(HERE / "room20.png", dpi=90, bbox_inches="tight")
    plt.close(fig)


if __name__ == "__main__":
    stepping_areas()
    if (ROOT / "assets" / "scenes" / "room20.json").is_file():
        room()
