"""Regenerates the README pictures: ``python docs/img/make_images.py`` (needs footplan[plot])."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

import footplan  # noqa: E402
from footplan import plot  # noqa: E402

HERE = Path(__file__).resolve().parent


def stepping_areas() -> None:
    robot = footplan.Robot.saika3()
    fig, (a, b) = plt.subplots(1, 2, figsize=(14, 6.5))
    plot.stepping_area(footplan.stepping_area(robot, posture="normal"), ax=a, legend=False)
    plot.stepping_area(footplan.stepping_area(robot, posture="enhanced"), ax=b)
    fig.tight_layout()
    fig.savefig(HERE / "stepping_areas.png", dpi=90, bbox_inches="tight")
    plt.close(fig)


def room() -> None:
    # As the README's caption says: room20 at the default settings, drawn by plot.plan's own
    # figure (its layout keeps the legend inside the image).
    scene = footplan.scenes.load("room20")
    result = footplan.plan(scene)
    fig = plot.plan(result, scene).figure
    fig.savefig(HERE / "room20.png", dpi=90, bbox_inches="tight")
    plt.close(fig)


if __name__ == "__main__":
    stepping_areas()
    room()
