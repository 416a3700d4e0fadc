"""Drawing stepping areas and plans with matplotlib (``pip install "footplan[plot]"``).

:func:`stepping_area` draws the chapter's Figs. 2 and 4: the stepping-area raster classified
into stable-and-reachable, joint-limited, on-the-other-foot and unstable cells, both soles and
the outline of the region the planner may use. :func:`plan` draws Figs. 11-15: the obstacles
shaded by type, every alternative path, the best path and its footprints.

Both functions take an optional matplotlib ``Axes`` and return the ``Axes`` they drew on.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, Optional, Sequence, Tuple

import numpy as np

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes

    from ._core import Plan, Robot, Scene, SteppingArea

__all__ = ["stepping_area", "plan", "CLASS_STYLES", "OBSTACLE_STYLES"]

#: (label, face colour, hatch) per stepping-area class code, after Fig. 2 of the chapter.
CLASS_STYLES = {
    0: ("stable and reachable", "#f2d31b", "+"),
    1: ("stable, joint-limited", "#3b73d9", "|"),
    2: ("stable, on the other foot", "#d93b3b", "-"),
    3: ("unstable", "#e8e8e8", ""),
}

#: (label, face colour, hatch) per obstacle type (section 5.1).
OBSTACLE_STYLES = {
    1: ("type 1: step over", "#9ecae1", ""),
    2: ("type 2: walk around", "#6b6b6b", ""),
    3: ("type 3: walk around, arms clear", "#c9a27e", "///"),
}

LEFT_COLOUR = "#1f5fbf"
RIGHT_COLOUR = "#c0392b"


def _pyplot():
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - exercised only without matplotlib
        raise ImportError(
            "footplan.plot needs matplotlib; install it with: pip install \"footplan[plot]\""
        ) from e
    return plt


def _axes(ax: Optional["Axes"], figsize: Tuple[float, float] = (7.0, 7.0)) -> "Axes":
    """`ax`, or the axes of a new figure whose constrained layout keeps the legend (drawn
    outside the axes, on the right) inside the saved image, even without bbox_inches="tight"."""
    if ax is not None:
        return ax
    plt = _pyplot()
    _, ax = plt.subplots(figsize=figsize, layout="constrained")
    return ax


def _sole(x: float, y: float, theta: float, length: float, width: float) -> np.ndarray:
    """Corners of a sole rectangle centred at (x, y) heading theta (counter-clockwise)."""
    c, s = math.cos(theta), math.sin(theta)
    f = np.array([c, s]) * (length / 2.0)
    lft = np.array([-s, c]) * (width / 2.0)
    centre = np.array([x, y])
    return np.array([centre + f - lft, centre + f + lft, centre - f + lft, centre - f - lft])


def _edges(values: Sequence[float]) -> np.ndarray:
    """Cell edges for cell-centre coordinates (uniform or not)."""
    v = np.asarray(values, dtype=float)
    if v.size == 1:
        return np.array([v[0] - 0.005, v[0] + 0.005])
    mid = (v[1:] + v[:-1]) / 2.0
    return np.concatenate([[v[0] - (mid[0] - v[0])], mid, [v[-1] + (v[-1] - mid[-1])]])


def stepping_area(area: "SteppingArea", ax: Optional["Axes"] = None, legend: bool = True) -> "Axes":
    """Draw a stepping area (Fig. 2 for the normal posture, Fig. 4 for the enhanced one).

    The raster is drawn in the support foot's frame (support sole centred at the origin,
    x forward, y to the left): every class with its own colour and hatching, the support sole
    and the swing sole at its normal-stance position outlined, and the region the planner
    uses (``area.usable``) outlined with a thick continuous line.
    """
    from matplotlib.colors import BoundaryNorm, ListedColormap
    from matplotlib.patches import Patch, Polygon

    ax = _axes(ax)
    xs = np.asarray(area.xs, dtype=float)
    ys = np.asarray(area.ys, dtype=float)
    classes = np.asarray(area.classes)
    codes = sorted(CLASS_STYLES)
    cmap = ListedColormap([CLASS_STYLES[c][1] for c in codes])
    norm = BoundaryNorm([c - 0.5 for c in codes] + [codes[-1] + 0.5], cmap.N)
    ax.pcolormesh(_edges(xs), _edges(ys), classes, cmap=cmap, norm=norm, shading="flat")

    # Hatching per class, as in the chapter's black-and-white figure.
    for code in codes:
        hatch = CLASS_STYLES[code][2]
        mask = classes == code
        if hatch and mask.any() and len(xs) > 1 and len(ys) > 1:
            ax.contourf(xs, ys, mask.astype(float), levels=[0.5, 1.5], colors="none",
                        hatches=[hatch])

    usable = np.asarray(area.usable, dtype=bool)
    if usable.any() and len(xs) > 1 and len(ys) > 1:
        ax.contour(xs, ys, usable.astype(float), levels=[0.5], colors="black", linewidths=2.2)

    length, width, stance = area.foot_length, area.foot_width, area.stance_width
    side = -1.0 if area.support == "left" else 1.0  # the swing foot's side
    for (x, y), style in (((0.0, 0.0), "-"), ((0.0, side * stance), "--")):
        ax.add_patch(Polygon(_sole(x, y, 0.0, length, width), closed=True, fill=False,
                             edgecolor="black", linewidth=1.6, linestyle=style))
    ax.plot([0.0], [0.0], marker="+", color="black")

    if legend:
        from matplotlib.lines import Line2D

        handles: list = [
            Patch(facecolor=CLASS_STYLES[c][1], hatch=CLASS_STYLES[c][2], edgecolor="black",
                  label=CLASS_STYLES[c][0])
            for c in codes
        ]
        handles.append(Line2D([], [], color="black", linewidth=2.2, label="usable for planning"))
        handles.append(Line2D([], [], color="black", linewidth=1.6, label=f"{area.support} (support) sole"))
        handles.append(Line2D([], [], color="black", linewidth=1.6, linestyle="--",
                              label="swing sole, normal stance"))
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize="small",
                  frameon=False)

    swing = "right" if area.support == "left" else "left"
    ax.set_title(
        f"{area.posture.capitalize()} stepping area: {swing} foot, supported on the {area.support}\n"
        f"max step {area.max_step_length:.3f} m, gap {area.gap:.3f} m"
    )
    ax.set_xlabel("x, forward (m)")
    ax.set_ylabel("y, left (m)")
    ax.set_aspect("equal")
    ex, ey = _edges(xs), _edges(ys)
    pad = 0.01
    ax.set_xlim(min(ex[0], -length / 2 - pad), max(ex[-1], length / 2 + pad))
    ax.set_ylim(min(ey[0], side * stance - width / 2 - pad, -width / 2 - pad),
                max(ey[-1], side * stance + width / 2 + pad, width / 2 + pad))
    return ax


def _pose(p: Any) -> Tuple[float, float, Optional[float]]:
    if isinstance(p, dict):
        theta = p.get("theta")
        return float(p["x"]), float(p["y"]), None if theta is None else float(theta)
    seq = list(p)
    return float(seq[0]), float(seq[1]), float(seq[2]) if len(seq) > 2 and seq[2] is not None else None


def plan(
    plan: "Plan",
    scene: "Scene",
    ax: Optional["Axes"] = None,
    alternatives: bool = True,
    robot: Optional["Robot"] = None,
    legend: bool = True,
) -> "Axes":
    """Draw a plan over its scene (Figs. 11-15 of the chapter).

    Obstacles are shaded by type (1: can be stepped over, 2: walked around, 3: walked around
    with a wider berth for the arms, hatched); with ``alternatives`` every alternative path
    the planner found is drawn thin, the best path bold; the best path's footprints are drawn
    as soles, left and right in different colours, enhanced (step-over) steps filled; the
    start and the goal are marked. ``robot`` (default the bundled Saika-3) classifies the
    obstacles; it should be the robot the plan was made for.
    """
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch, Polygon

    ax = _axes(ax, (10.0, 7.0))
    types = scene.obstacle_types(robot)
    used_types = set()
    for obstacle, kind in zip(scene.obstacles, types):
        label, colour, hatch = OBSTACLE_STYLES.get(int(kind), OBSTACLE_STYLES[2])
        used_types.add(int(kind))
        ax.add_patch(Polygon(np.asarray(obstacle["corners"], dtype=float), closed=True,
                             facecolor=colour, edgecolor="black", linewidth=0.8, hatch=hatch,
                             zorder=1))

    best = None
    for path in plan.paths:
        pts = np.asarray(path["waypoints"], dtype=float).reshape(-1, 2)
        if path.get("best"):
            best = pts
        elif alternatives and len(pts):
            ax.plot(pts[:, 0], pts[:, 1], color="#7f7f7f", linewidth=0.6, alpha=0.8, zorder=2)
    if best is not None and len(best):
        ax.plot(best[:, 0], best[:, 1], color="black", linewidth=2.4, zorder=4)

    length = float(plan.robot.get("foot_length", 0.18))
    width = float(plan.robot.get("foot_width", 0.10))
    enhanced_seen = False
    for step in plan.footsteps:
        colour = LEFT_COLOUR if step.foot == "left" else RIGHT_COLOUR
        enhanced = step.kind == "enhanced"
        enhanced_seen |= enhanced
        ax.add_patch(Polygon(_sole(step.x, step.y, step.theta, length, width), closed=True,
                             facecolor=colour if enhanced else "none",
                             alpha=0.9 if enhanced else 1.0, edgecolor=colour,
                             linewidth=1.4 if enhanced else 0.9, zorder=5))
        if enhanced:
            ax.plot([step.x], [step.y], marker="*", markersize=9, color="gold",
                    markeredgecolor="black", zorder=6)

    sx, sy, st = _pose(scene.start)
    gx, gy, gt = _pose(scene.goal)
    ax.plot([sx], [sy], marker="o", markersize=9, color="#2ca02c", markeredgecolor="black", zorder=7)
    ax.plot([gx], [gy], marker="X", markersize=11, color="#d62728", markeredgecolor="black", zorder=7)
    arrow = 0.25
    for x, y, t, c in ((sx, sy, st, "#2ca02c"), (gx, gy, gt, "#d62728")):
        if t is not None:
            ax.annotate("", xy=(x + arrow * math.cos(t), y + arrow * math.sin(t)), xytext=(x, y),
                        arrowprops=dict(arrowstyle="->", color=c, linewidth=1.5), zorder=7)

    if legend:
        handles: list = [
            Patch(facecolor=OBSTACLE_STYLES[t][1], hatch=OBSTACLE_STYLES[t][2], edgecolor="black",
                  label=OBSTACLE_STYLES[t][0])
            for t in sorted(used_types)
        ]
        if alternatives and len(plan.paths) > 1:
            handles.append(Line2D([], [], color="#7f7f7f", linewidth=0.6, label="alternative paths"))
        if best is not None:
            handles.append(Line2D([], [], color="black", linewidth=2.4, label="best path"))
        if plan.footsteps:
            handles.append(Patch(facecolor="none", edgecolor=LEFT_COLOUR, label="left foot"))
            handles.append(Patch(facecolor="none", edgecolor=RIGHT_COLOUR, label="right foot"))
        if enhanced_seen:
            handles.append(Line2D([], [], marker="*", color="gold", markeredgecolor="black",
                                  linestyle="none", markersize=9, label="step over (enhanced)"))
        handles.append(Line2D([], [], marker="o", color="#2ca02c", markeredgecolor="black",
                              linestyle="none", label="start"))
        handles.append(Line2D([], [], marker="X", color="#d62728", markeredgecolor="black",
                              linestyle="none", label="goal"))
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize="small",
                  frameon=False)

    stats = plan.stats
    if plan.found:
        # The chapter counts its paths as section 5.6 does; other planners have just theirs.
        paths = stats.get("alternatives", stats.get("paths", 0))
        title = (f"{plan.planner}: cost {plan.cost}, {max(len(plan.footsteps) - 2, 0)} steps, "
                 f"{stats.get('nodes', 0)} nodes, {paths} path{'' if paths == 1 else 's'}, "
                 f"{stats.get('planning_time_ms', 0.0):.1f} ms")
    else:
        title = f"{plan.planner}: no plan ({plan.status}), {stats.get('nodes', 0)} nodes"
    ax.set_title(title)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.margins(0.05)
    return ax
