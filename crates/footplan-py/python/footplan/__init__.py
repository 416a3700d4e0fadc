"""footplan: human-like footstep planning for humanoid robots.

After Ayaz et al., "A Human-Like Approach to Footstep Planning" (2007). The planning, the
robot analysis and the scene handling are implemented in Rust (``footplan._core``); this
package re-exports them and adds the bundled scenes (:mod:`footplan.scenes`), batches
(:func:`plan_many`), timed walking patterns (:func:`timed`), the 3-D view (:mod:`footplan.view`),
plotting (:mod:`footplan.plot`) and a command line (:mod:`footplan.cli`).

>>> import footplan
>>> robot = footplan.Robot.saika3()
>>> area = footplan.stepping_area(robot)
>>> area.classes.shape == (len(area.ys), len(area.xs))
True
>>> footplan.plan(footplan.scenes.load("room20"), robot).found
True
"""

from ._core import (
    AREA_DEFAULTS,
    CHOICES,
    JOINT_LIMITED,
    ON_OTHER_FOOT,
    PLAN_DEFAULTS,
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
    Walk,
    WalkingError,
    plan,
    stepping_area,
    timed,
)
from . import scenes, view
from .batch import BatchResult, plan_many

__all__ = [
    "AREA_DEFAULTS",
    "CHOICES",
    "JOINT_LIMITED",
    "ON_OTHER_FOOT",
    "PLAN_DEFAULTS",
    "STABLE_REACHABLE",
    "UNSTABLE",
    "BatchResult",
    "Footstep",
    "FootplanError",
    "Plan",
    "PlanError",
    "Robot",
    "RobotError",
    "Scene",
    "SceneError",
    "SteppingArea",
    "Walk",
    "WalkingError",
    "__version__",
    "plan",
    "plan_many",
    "scenes",
    "stepping_area",
    "timed",
    "view",
]
