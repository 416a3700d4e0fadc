"""footplan: human-like footstep planning for humanoid robots.

After Ayaz et al., "A Human-Like Approach to Footstep Planning" (2007). The planning, the
robot analysis and the scene handling are implemented in Rust (``footplan._core``); this
package re-exports them and adds plotting (:mod:`footplan.plot`) and a command line
(:mod:`footplan.cli`).

>>> import footplan
>>> robot = footplan.Robot.saika3()
>>> area = footplan.stepping_area(robot)
>>> area.classes.shape == (len(area.ys), len(area.xs))
True
"""

from ._core import (
    JOINT_LIMITED,
    ON_OTHER_FOOT,
    STABLE_REACHABLE,
    UNSTABLE,
    Footstep,
    FootplanError,
    Plan,
    PlanError,
    Robot,
    RobotError,
    Scene,
    SceneError,
    SteppingArea,
    __version__,
    plan,
    stepping_area,
)

__all__ = [
    "JOINT_LIMITED",
    "ON_OTHER_FOOT",
    "STABLE_REACHABLE",
    "UNSTABLE",
    "Footstep",
    "FootplanError",
    "Plan",
    "PlanError",
    "Robot",
    "RobotError",
    "Scene",
    "SceneError",
    "SteppingArea",
    "__version__",
    "plan",
    "stepping_area",
]
