"""Arguments shared by the ``footplan`` subcommands: value types checked while parsing (so a
bad value is a usage error before any work), the planner options with the core's defaults in
their help, and the checks of output paths that run before planning."""

from __future__ import annotations

import argparse
import os
import sys
from typing import List, Optional, Sequence


class _UsageError(Exception):
    """Raised instead of argparse's multi-line usage message; main() prints it on one line."""


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if value <= 0:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return value


def _odd_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an odd integer >= 3, got {text!r}") from None
    if value < 3 or value % 2 == 0:
        raise argparse.ArgumentTypeError(f"expected an odd integer >= 3, got {text!r}")
    return value


def _number(text: str, low: float, *, positive: bool) -> float:
    what = "a positive number" if positive else "a number >= 0"
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}") from None
    if not (value > low if positive else value >= low) or value == float("inf") or value != value:
        raise argparse.ArgumentTypeError(f"expected {what}, got {text!r}")
    return value


def _positive_float(text: str) -> float:
    return _number(text, 0.0, positive=True)


def _non_negative_float(text: str) -> float:
    return _number(text, 0.0, positive=False)


def _robot_argument(p: argparse.ArgumentParser) -> None:
    p.add_argument("--robot", metavar="URDF",
                   help="robot URDF, with URDF_STEM.footplan.json beside it if any (default: the bundled Saika-3)")
    p.add_argument("--package-dir", metavar="DIR", action="append", default=[],
                   help="a folder holding ROS packages (or being one) for the URDF's package:// meshes; "
                        "repeatable; searched before the folders above the URDF and ROS_PACKAGE_PATH")
    p.add_argument("--sidecar", metavar="JSON",
                   help="the robot's .footplan.json (feet, sole, postures) instead of the one beside the URDF")
    p.add_argument("--joint-limits", choices=("urdf", "ignore"), default=None,
                   help="'ignore' plans as if the URDF's joint limits were absent, for a model whose limits are "
                        "known to be wrong (default: the sidecar's choice, else 'urdf')")


def _plot_argument(p: argparse.ArgumentParser, what: str) -> None:
    p.add_argument("--plot", metavar="OUT.png",
                   help=f"draw {what} to an image file (needs matplotlib: pip install \"footplan[plot]\")")


def _plan_options(p: argparse.ArgumentParser) -> None:
    """The planner options shared by ``plan`` and ``batch``; defaults are the core's."""
    from . import CHOICES, PLAN_DEFAULTS as D

    g = p.add_argument_group("planner options (defaults are the core's)")
    g.add_argument("--planner", choices=CHOICES["planner"], default=None,
                   help=f"humanlike: the chapter's planner, milliseconds per room; astar, greedy: "
                        f"footstep-lattice baselines that may take tens of seconds and millions "
                        f"of states per room (bound them with --timeout-ms) (default: {D['planner']})")
    g.add_argument("--search", choices=CHOICES["search"], default=None,
                   help=f"tree search of the human-like planner: bnb (branch and bound) or "
                        f"exhaustive (the chapter's; same best path, slower) (default: {D['search']})")
    g.add_argument("--mesh-lines", type=_odd_int, default=None, metavar="N",
                   help=f"collision-check lines across the feet between two stances, an odd integer "
                        f">= 3 (at most 1001): more lines check the swept area more densely, fewer "
                        f"plan faster; the chapter compares 3 and 27 (default: {D['mesh_lines']})")
    g.add_argument("--max-nodes", type=_positive_int, default=None, metavar="N",
                   help=f"stop after generating N footsteps (tree nodes or lattice states) "
                        f"(default: {D['max_nodes']})")
    g.add_argument("--timeout-ms", type=_positive_float, default=None, metavar="T",
                   help="stop after T milliseconds with the best plan so far (default: no limit)")
    g.add_argument("--clearance", type=_non_negative_float, default=None, metavar="M",
                   help=f"extra distance kept from obstacles, metres: by the human-like pivots "
                        f"round corners and step-over gaps, by the A*'s padded soles (a human-like "
                        f"walk along a side is checked by the soles' mesh alone) "
                        f"(default: {D['clearance']})")
    g.add_argument("--goal-tolerance", type=_positive_float, default=None, metavar="M",
                   help=f"how close the final stance midpoint must come to the goal, metres "
                        f"(default: {D['goal_tolerance']})")
    g.add_argument("--heading-tolerance", type=_non_negative_float, default=None, metavar="RAD",
                   help=f"how far the final heading may differ from the goal's, radians; saves the "
                        f"last turning steps (default: {D['heading_tolerance']}, exactly)")
    g.add_argument("--shortcut", action=argparse.BooleanOptionalAction, default=None,
                   help=f"walk the best path again, heading straight for later waypoints in clear "
                        f"view where cheaper (default: {'on' if D['shortcut'] else 'off'})")
    g.add_argument("--merge-pivots", action=argparse.BooleanOptionalAction, default=None,
                   help=f"keep only the cheapest alternative reaching the same pivot anywhere in the "
                        f"tree; off: only within one intermediate path, as in the chapter "
                        f"(default: {'on' if D['merge_pivots'] else 'off'})")
    g.add_argument("--widen", action=argparse.BooleanOptionalAction, default=None,
                   help=f"let a walk to a pivot stop up to half a step short of it, and when the first "
                        f"tree holds no way, search again with pivots reached exactly, then with roomy "
                        f"berths; off: one search, every pivot reached exactly, as in the chapter "
                        f"(default: {'on' if D['widen'] else 'off'})")
    g.add_argument("--fallback", action=argparse.BooleanOptionalAction, default=None,
                   help=f"when the tree finds no plan: the 2D route (an enclosed goal ends the run), "
                        f"the tree leg by leg along it, then the A*; trips of 30 m or more are walked leg by leg "
                        f"along the route first (default: {'on' if D['fallback'] else 'off'})")
    g.add_argument("--chapter", action="store_true",
                   help="the chapter's own tree and nothing more: --no-shortcut --no-merge-pivots "
                        "--no-widen --no-fallback (an explicit flag still wins); with --search exhaustive "
                        "it lists every alternative the chapter's rules trace")


def _options(args: argparse.Namespace) -> dict:
    """The planner options given on the command line (the rest keep the core's defaults).
    Every core option has a flag of the same name (``mesh_lines``: ``--mesh-lines``)."""
    from . import PLAN_DEFAULTS

    opts = {k: getattr(args, k) for k in PLAN_DEFAULTS if getattr(args, k, None) is not None}
    if getattr(args, "chapter", False):
        for k in ("shortcut", "merge_pivots", "widen", "fallback"):
            opts.setdefault(k, False)
    return opts


def _warn_slow(args: argparse.Namespace) -> None:
    """On a terminal, say that the lattice planners can be slow when nothing bounds them."""
    if args.planner in ("astar", "greedy") and args.timeout_ms is None and sys.stderr.isatty():
        print(f"footplan: note: the {args.planner} planner may take tens of seconds; "
              f"--timeout-ms bounds it", file=sys.stderr)


def _check_output(path: Optional[str], suffixes: Sequence[str] = ()) -> None:
    """Fails before any work when `path` could not be written (missing or read-only folder)."""
    if path is None:
        return
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise _UsageError(f"cannot write {path}: folder {folder} does not exist")
    if not os.access(folder, os.W_OK):
        raise _UsageError(f"cannot write {path}: folder {folder} is not writable")
    if suffixes and not path.endswith(tuple(suffixes)):
        raise _UsageError(f"cannot write {path}: the name must end in {' or '.join(suffixes)}")


def _check_plot(path: Optional[str]) -> None:
    if path is None:
        return
    _check_output(path)
    if os.path.isdir(path):
        raise _UsageError(f"cannot write {path}: it is a folder")
    try:
        from matplotlib.backend_bases import FigureCanvasBase
    except ImportError:
        raise ImportError('--plot needs matplotlib; install it with: pip install "footplan[plot]"') from None
    # Matplotlib would write a name without a known suffix under another name (OUT.png) and
    # fail on an unknown one only after planning.
    formats = sorted(FigureCanvasBase.get_supported_filetypes())
    suffix = os.path.splitext(path)[1].lstrip(".").lower()
    if suffix not in formats:
        raise _UsageError(f"cannot write {path}: the name must end in an image suffix "
                          f"({', '.join('.' + f for f in formats)})")


def _robot(path: Optional[str], package_dirs: Optional[List[str]] = None, sidecar: Optional[str] = None,
           joint_limits: Optional[str] = None):
    from . import Robot

    if path == "":
        # An unset variable ('--robot "$URDF"') must not plan for the bundled robot instead.
        raise _UsageError("--robot needs a URDF path, got an empty string")
    if path is None:
        for given, flag in ((package_dirs, "--package-dir"), (sidecar, "--sidecar"), (joint_limits, "--joint-limits")):
            if given:
                raise _UsageError(f"{flag} needs --robot")
        return None
    return Robot.from_urdf(path, package_dirs=package_dirs or None, sidecar=sidecar, joint_limits=joint_limits)


def _save(fig, out: str) -> None:
    fig.savefig(out, dpi=120, bbox_inches="tight")
