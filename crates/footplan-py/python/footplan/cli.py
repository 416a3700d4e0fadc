"""The ``footplan`` command line.

``footplan plan SCENE`` plans footsteps for a JSON scene and prints a summary (or the plan
JSON with ``--json``); ``footplan area`` analyses the robot's stepping area. ``--plot OUT.png``
draws the result.

Exit status: 0 when a plan was found (or the area was computed), 1 when the planner found
no plan, 2 on invalid input, with exactly one line ``footplan: error: <message>`` on stderr;
141, silently, when whatever reads the output closes it early (``footplan plan ... | head``).
"""

from __future__ import annotations

import argparse
import os
import sys
from typing import List, NoReturn, Optional, Sequence

PROG = "footplan"


class _UsageError(Exception):
    """Raised instead of argparse's multi-line usage message."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # one line, exit 2, handled in main()
        raise _UsageError(message)


def _positive_int(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}") from None
    if value <= 0:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {text!r}")
    return value


def _positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}") from None
    if not value > 0.0 or value == float("inf"):
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}")
    return value


def build_parser() -> argparse.ArgumentParser:
    """The argument parser (exposed for documentation and tests)."""
    parser = _Parser(
        prog=PROG,
        description="Human-like footstep planning for humanoid robots (Ayaz et al., 2007).",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True

    p = sub.add_parser("plan", help="plan footsteps for a JSON scene")
    p.add_argument("scene", metavar="SCENE", help="scene JSON file")
    p.add_argument("--robot", metavar="URDF", help="robot URDF (default: the bundled Saika-3)")
    p.add_argument("--mesh-lines", type=_positive_int, default=27, metavar="N",
                   help="collision-mesh lines between stances (default 27)")
    p.add_argument("--planner", choices=["humanlike", "astar", "greedy"], default="humanlike")
    p.add_argument("--search", choices=["bnb", "exhaustive"], default="bnb",
                   help="best-path search of the human-like planner (default bnb)")
    p.add_argument("--max-nodes", type=_positive_int, default=None, metavar="N",
                   help="node budget")
    p.add_argument("--timeout-ms", type=_positive_float, default=None, metavar="T",
                   help="time budget in milliseconds")
    p.add_argument("--json", action="store_true", help="print the plan as JSON")
    p.add_argument("--plot", metavar="OUT.png", help="draw the plan to an image file")

    a = sub.add_parser("area", help="compute the robot's stepping area")
    a.add_argument("--robot", metavar="URDF", help="robot URDF (default: the bundled Saika-3)")
    a.add_argument("--posture", choices=["normal", "enhanced"], default="normal")
    a.add_argument("--support", choices=["left", "right"], default="left",
                   help="the supporting foot (default left: the right foot steps)")
    a.add_argument("--plot", metavar="OUT.png", help="draw the stepping area to an image file")

    from .view import add_cli_arguments

    add_cli_arguments(sub.add_parser("view", help="write the 3-D playback of a plan as HTML"))
    return parser


def _robot(path: Optional[str]):
    from . import Robot

    return Robot.from_urdf(path) if path else None


def _save(fig, out: str) -> None:
    fig.savefig(out, dpi=120, bbox_inches="tight")


def _cmd_plan(args: argparse.Namespace) -> int:
    import footplan

    scene = footplan.Scene.load(args.scene)
    robot = _robot(args.robot)
    result = footplan.plan(
        scene,
        robot=robot,
        mesh_lines=args.mesh_lines,
        planner=args.planner,
        search=args.search,
        max_nodes=args.max_nodes,
        timeout_ms=args.timeout_ms,
    )
    if args.json:
        print(result.to_json())
    else:
        stats = result.stats
        steps = max(len(result.footsteps) - 2, 0) if result.found else 0
        print(f"found: {'yes' if result.found else 'no'} ({result.status})")
        print(f"planner: {result.planner}")
        print(f"steps: {steps}")
        print(f"cost: {result.cost}")
        print(f"nodes: {stats.get('nodes', 0)}")
        print(f"paths: {stats.get('paths', 0)}")
        print(f"planning time: {stats.get('planning_time_ms', 0.0):.1f} ms")
    if args.plot:
        from . import plot

        fig = plot.plan(result, scene, robot=robot).figure
        _save(fig, args.plot)
        if not args.json:
            print(f"plot: {args.plot}")
    return 0 if result.found else 1


def _cmd_area(args: argparse.Namespace) -> int:
    import footplan

    robot = _robot(args.robot) or footplan.Robot.saika3()
    area = footplan.stepping_area(robot, posture=args.posture, support=args.support)
    print(f"robot: {robot.name}")
    print(f"posture: {area.posture}, support: {area.support}")
    print(f"grid: {len(area.xs)} x {len(area.ys)} cells")
    print(f"max step length: {area.max_step_length:.3f} m")
    print(f"gap: {area.gap:.3f} m")
    print(f"usable area: {area.usable_area:.4f} m^2")
    print(f"lateral range: {area.lateral_range:.3f} m")
    if args.plot:
        from . import plot

        fig = plot.stepping_area(area).figure
        _save(fig, args.plot)
        print(f"plot: {args.plot}")
    return 0


def _one_line(message: object) -> str:
    text = " ".join(str(message).split())
    return text or type(message).__name__


def _silence_stdout() -> None:
    """Points stdout at /dev/null so that flushing it at exit does not fail again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):
        pass


def main(argv: Optional[Sequence[str]] = None) -> int:
    """Run the command line; returns the exit status."""
    parser = build_parser()
    arguments: List[str] = list(sys.argv[1:] if argv is None else argv)
    try:
        args = parser.parse_args(arguments)
        if args.command == "view":
            from .view import cli_view

            status = cli_view(args)
        else:
            status = _cmd_plan(args) if args.command == "plan" else _cmd_area(args)
        # A reader that went away is noticed here, not at interpreter exit.
        sys.stdout.flush()
        return status
    except BrokenPipeError:
        # `footplan plan ... | head`: the reader has all it wanted; nothing to report.
        _silence_stdout()
        return 141
    except _UsageError as e:
        message = _one_line(e)
    except OSError as e:  # unreadable or unwritable files
        if e.filename is not None and e.strerror:
            message = f"{e.strerror}: {e.filename}"
        else:
            message = _one_line(e)
    except ImportError as e:  # matplotlib missing for --plot
        message = _one_line(e)
    except ValueError as e:  # footplan.FootplanError and its subclasses
        message = _one_line(e)
    print(f"{PROG}: error: {message}", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
