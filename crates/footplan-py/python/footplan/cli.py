"""The ``footplan`` command line.

``footplan plan SCENE`` plans footsteps for a scene file or a bundled scene's name and prints a
summary (or the plan JSON with ``--json``); ``footplan batch`` plans many scenes on all cores;
``footplan scenes`` lists the bundled scenes; ``footplan area`` analyses the robot's stepping
area. ``--plot OUT.png`` draws the result.

Exit status: 0 when a plan was found (or the area was computed), 1 when the planner found
no plan (for ``batch``: when any scene has no plan), 2 on invalid input, with exactly one line
``footplan: error: <message>`` on stderr; 141, silently, when whatever reads the output closes
it early (``footplan plan ... | head``). Output paths are checked before any planning.

Subcommands live in :data:`COMMANDS`: :func:`command` registers one (a function adding its
arguments, and one running it), so a new subcommand is one decorated pair of functions.
"""

from __future__ import annotations

import argparse
import glob
import os
import sys
import time
from typing import Callable, Dict, List, NamedTuple, NoReturn, Optional, Sequence

PROG = "footplan"


class _UsageError(Exception):
    """Raised instead of argparse's multi-line usage message."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:  # one line, exit 2, handled in main()
        raise _UsageError(message)


class Command(NamedTuple):
    """A subcommand: its one-line help, how it adds its arguments, and how it runs."""

    help: str
    configure: Callable[[argparse.ArgumentParser], None]
    run: Callable[[argparse.Namespace], int]


#: The subcommands in the order ``footplan --help`` lists them.
COMMANDS: Dict[str, Command] = {}


def command(name: str, help: str, configure: Callable[[argparse.ArgumentParser], None]):
    """Registers the decorated ``run(args) -> exit status`` as subcommand ``name``."""

    def register(run: Callable[[argparse.Namespace], int]) -> Callable[[argparse.Namespace], int]:
        COMMANDS[name] = Command(help, configure, run)
        return run

    return register


# ---------------------------------------------------------------------------------------------
# Argument types: checked while parsing, so a bad value is a usage error before any work.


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
                   help=f"extra distance kept from obstacles by soles and pivots, metres "
                        f"(default: {D['clearance']})")
    g.add_argument("--goal-tolerance", type=_positive_float, default=None, metavar="M",
                   help=f"how close the final stance midpoint must come to the goal, metres "
                        f"(default: {D['goal_tolerance']})")
    g.add_argument("--shortcut", action=argparse.BooleanOptionalAction, default=None,
                   help=f"walk the best path again, heading straight for later waypoints in clear "
                        f"view where cheaper (default: {'on' if D['shortcut'] else 'off'})")
    g.add_argument("--merge-pivots", action=argparse.BooleanOptionalAction, default=None,
                   help=f"keep only the cheapest alternative reaching the same pivot anywhere in the "
                        f"tree; off: only within one intermediate path, as in the chapter "
                        f"(default: {'on' if D['merge_pivots'] else 'off'})")


def _options(args: argparse.Namespace) -> dict:
    """The planner options given on the command line (the rest keep the core's defaults).
    Every core option has a flag of the same name (``mesh_lines``: ``--mesh-lines``)."""
    from . import PLAN_DEFAULTS

    return {k: getattr(args, k) for k in PLAN_DEFAULTS if getattr(args, k) is not None}


def _warn_slow(args: argparse.Namespace) -> None:
    """On a terminal, say that the lattice planners can be slow when nothing bounds them."""
    if args.planner in ("astar", "greedy") and args.timeout_ms is None and sys.stderr.isatty():
        print(f"{PROG}: note: the {args.planner} planner may take tens of seconds; "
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
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        raise ImportError('--plot needs matplotlib; install it with: pip install "footplan[plot]"') from None


def _robot(path: Optional[str]):
    from . import Robot

    return Robot.from_urdf(path) if path else None


def _save(fig, out: str) -> None:
    fig.savefig(out, dpi=120, bbox_inches="tight")


# ---------------------------------------------------------------------------------------------
# footplan plan


def _configure_plan(p: argparse.ArgumentParser) -> None:
    p.add_argument("scene", metavar="SCENE",
                   help="scene JSON file, or the name of a bundled scene (footplan scenes lists them)")
    _robot_argument(p)
    _plan_options(p)
    p.add_argument("--json", action="store_true", help="print the plan as JSON instead of a summary")
    _plot_argument(p, "the plan")


@command("plan", "plan footsteps for a scene (a JSON file or a bundled scene's name)", _configure_plan)
def _cmd_plan(args: argparse.Namespace) -> int:
    import footplan

    _check_plot(args.plot)
    scene = footplan.Scene.load(footplan.scenes.resolve(args.scene))
    robot = _robot(args.robot)
    _warn_slow(args)
    result = footplan.plan(scene, robot, **_options(args))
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


# ---------------------------------------------------------------------------------------------
# footplan batch


def _configure_batch(p: argparse.ArgumentParser) -> None:
    p.add_argument("inputs", metavar="DIR_OR_GLOB", nargs="+",
                   help="scene files: a folder (its *.json), a glob pattern such as 'rooms/*.json' "
                        "(quoted), a file, or a bundled scene's name")
    p.add_argument("--out", required=True, metavar="PLANS",
                   help="output file: PLANS.jsonl (one JSON record per scene) or PLANS.parquet "
                        "(needs pyarrow); columns index, source, error, found, status, cost, steps, "
                        "nodes, planning_time_ms, plan")
    p.add_argument("--workers", type=_positive_int, default=None, metavar="N",
                   help="planning threads (default: one per core)")
    p.add_argument("--backend", choices=["local", "ray"], default="local",
                   help="local: Rust threads on this machine; ray: Ray tasks, on the cluster "
                        "ray.init finds or a local instance (pip install \"footplan[ray]\") "
                        "(default: local)")
    p.add_argument("--progress", action=argparse.BooleanOptionalAction, default=None,
                   help="progress bar on stderr (default: on a terminal only)")
    _robot_argument(p)
    _plan_options(p)


def _expand(inputs: Sequence[str]) -> List[str]:
    """Scene files of every input, each input's files sorted, in the order given."""
    files: List[str] = []
    for item in inputs:
        if os.path.isdir(item):
            found = sorted(glob.glob(os.path.join(item, "*.json")))
        elif glob.has_magic(item):
            found = sorted(glob.glob(item, recursive=True))
        else:
            found = [item]  # a file or a bundled name; a missing one is that row's error
        if not found:
            raise _UsageError(f"no scene files match {item}")
        files.extend(found)
    return files


def _write_rows(rows: List[dict], out: str) -> None:
    if out.endswith(".parquet"):
        import pyarrow as pa
        import pyarrow.parquet as pq

        schema = pa.schema([("index", pa.int64()), ("source", pa.string()), ("error", pa.string()),
                            ("found", pa.bool_()), ("status", pa.string()), ("cost", pa.int64()),
                            ("steps", pa.int64()), ("nodes", pa.int64()),
                            ("planning_time_ms", pa.float64()), ("plan", pa.string())])
        pq.write_table(pa.Table.from_pylist(rows, schema=schema), out)
        return
    import json

    with open(out, "w", encoding="utf-8") as f:
        for row in rows:
            record = dict(row, plan=None if row["plan"] is None else json.loads(row["plan"]))
            f.write(json.dumps(record) + "\n")


@command("batch", "plan many scenes on all cores (or a Ray cluster) into one JSONL or Parquet file",
         _configure_batch)
def _cmd_batch(args: argparse.Namespace) -> int:
    import footplan
    from .batch import rows

    _check_output(args.out, (".jsonl", ".parquet"))
    if args.out.endswith(".parquet"):
        try:
            import pyarrow  # noqa: F401
        except ImportError:
            raise ImportError('a .parquet output needs pyarrow: pip install pyarrow') from None
    files = _expand(args.inputs)
    robot = _robot(args.robot)
    _warn_slow(args)
    start = time.perf_counter()
    results = footplan.plan_many(files, robot, workers=args.workers, backend=args.backend,
                                 progress=args.progress, **_options(args))
    seconds = time.perf_counter() - start
    table = rows(results)
    _write_rows(table, args.out)
    found = sum(1 for r in table if r["found"])
    errors = sum(1 for r in table if r["error"] is not None)
    print(f"scenes: {len(table)}, found: {found}, not found: {len(table) - found - errors}, "
          f"errors: {errors}")
    print(f"time: {seconds:.2f} s ({len(table) / max(seconds, 1e-9):.1f} scenes/s)")
    print(f"out: {args.out}")
    return 0 if found == len(table) else 1


# ---------------------------------------------------------------------------------------------
# footplan scenes


def _configure_scenes(p: argparse.ArgumentParser) -> None:
    p.add_argument("--paths", action="store_true", help="print each bundled scene's file path too")


@command("scenes", "list the bundled scenes (usable by name: footplan plan room20)", _configure_scenes)
def _cmd_scenes(args: argparse.Namespace) -> int:
    from . import scenes

    for name in scenes.names():
        s = scenes.load(name)
        line = f"{name:<14} {len(s):>3} obstacles  {s.name or ''}"
        print(f"{line}  {scenes.path(name)}" if args.paths else line)
    return 0


# ---------------------------------------------------------------------------------------------
# footplan area


def _configure_area(p: argparse.ArgumentParser) -> None:
    from . import AREA_DEFAULTS as D, CHOICES

    _robot_argument(p)
    p.add_argument("--posture", choices=CHOICES["posture"], default=None,
                   help=f"normal (Fig. 2) or enhanced, the lowered hip of Fig. 4 (default: {D['posture']})")
    p.add_argument("--support", choices=CHOICES["foot"], default=None,
                   help=f"the supporting foot; the other one steps (default: {D['support']})")
    _plot_argument(p, "the stepping area")


@command("area", "compute the robot's stepping area (Figs. 2 and 4)", _configure_area)
def _cmd_area(args: argparse.Namespace) -> int:
    import footplan

    _check_plot(args.plot)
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


# ---------------------------------------------------------------------------------------------
# The parser and main()


def build_parser() -> argparse.ArgumentParser:
    """The argument parser (exposed for documentation and tests)."""
    from . import __version__

    parser = _Parser(
        prog=PROG,
        description="Human-like footstep planning for humanoid robots (Ayaz et al., 2007).",
        epilog=f"Run '{PROG} COMMAND --help' for a command's options.",
    )
    parser.add_argument("--version", action="version", version=f"{PROG} {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name, cmd in COMMANDS.items():
        p = sub.add_parser(name, help=cmd.help, description=cmd.help[:1].upper() + cmd.help[1:] + ".")
        cmd.configure(p)
    return parser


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
    if not arguments:
        parser.print_help(sys.stderr)
        return 2
    try:
        args = parser.parse_args(arguments)
        if args.command is None:  # options only, e.g. a lone flag: show what to run
            parser.print_help(sys.stderr)
            return 2
        status = COMMANDS[args.command].run(args)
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
    except ImportError as e:  # matplotlib missing for --plot, pyarrow for .parquet, ray
        message = _one_line(e)
    except ValueError as e:  # footplan.FootplanError and its subclasses
        message = _one_line(e)
    print(f"{PROG}: error: {message}", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
