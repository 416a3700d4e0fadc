"""Stepping areas of three example-robot-data humanoids for docs/robot.md:
``python docs/img/make_robot_areas.py`` (needs footplan[plot] and example-robot-data)."""

import glob
import os
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

import footplan  # noqa: E402
from footplan import plot  # noqa: E402

HERE = Path(__file__).resolve().parent
ROBOTS = {
    "talos_reduced": "talos_data/robots/talos_reduced.urdf",
    "g1_29dof": "g1_description/urdf/g1_29dof_rev_1_0.urdf",
    "icub_reduced": "icub_description/robots/icub_reduced.urdf",
}


def data_dir() -> Path:
    for base in [sys.prefix, *sys.path]:
        for pattern in ("share/example-robot-data/robots", "cmeel.prefix/share/example-robot-data/robots"):
            for d in glob.glob(os.path.join(base, pattern)):
                return Path(d)
    raise SystemExit("example-robot-data is not installed")


def main() -> None:
    data = data_dir()
    for name, rel in ROBOTS.items():
        robot = footplan.Robot.from_urdf(str(data / rel))
        w = robot.walking_params["stance_width"]
        fig, (a, b) = plt.subplots(1, 2, figsize=(14, 6.5))
        size = max(0.4, 4 * w)
        for ax, posture, legend in ((a, "normal", False), (b, "enhanced", True)):
            area = footplan.stepping_area(robot, posture=posture, size=size, resolution=size / 40)
            plot.stepping_area(area, ax=ax, legend=legend)
            ax.set_title(f"{name}: {posture} posture")
        fig.tight_layout()
        fig.savefig(HERE / f"area_{name}.png", dpi=80, bbox_inches="tight")
        plt.close(fig)


if __name__ == "__main__":
    main()
