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

from ._cli_args import (  # noqa: F401 - shared with every subcommand, old and new
    _UsageError,
    _check_output,
    _check_plot,
    _non_negative_float,
    _odd_int,
    _options,
    _plan_options,
    _plot_argument,
    _positive_float,
    _positive_int,
    _robot,
    _robot_argument,
    _save,
    _warn_slow,
)

PROG = "footplan"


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
    robot = _robot(args.robot, args.package_dir, args.sidecar, args.joint_limits)
    _warn_slow(args)
    result = footplan.plan(scene, robot, **_options(args))
    if args.json:
        result.write_json(sys.stdout)
        sys.stdout.write("\n")
    else:
        stats = result.stats
        steps = max(len(result.footsteps) - 2, 0) if result.found else 0
        print(f"found: {'yes' if result.found else 'no'} ({result.status})")
        if result.reason:
            print(f"reason: {result.reason}")
        print(f"planner: {result.planner}")
        print(f"steps: {steps}")
        print(f"cost: {result.cost}")
        print(f"nodes: {stats.get('nodes', 0)}")
        print(f"paths: {stats.get('paths', 0)}")
        if stats.get("alternatives") is not None:
            print(f"alternatives (section 5.6 count): {stats['alternatives']}")
        print(f"planning time: {stats.get('planning_time_ms', 0.0):.1f} ms")
    if args.plot:
        from . import plot

        fig = plot.plan(result, scene, robot=robot).figure
        _save(fig, args.plot)
        if not args.json:
            print(f"plot: {args.plot}")
    return 0 if result.found else 1


# ---------------------------------------------------------------------------------------------
# footplan view


def _configure_view(p: argparse.ArgumentParser) -> None:
    from .view import add_cli_arguments

    add_cli_arguments(p)


@command("view", "write the 3-D playback of a plan (or of a scene it plans) as a self-contained HTML file",
         _configure_view)
def _cmd_view(args: argparse.Namespace) -> int:
    from .view import cli_view

    return cli_view(args)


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
    robot = _robot(args.robot, args.package_dir, args.sidecar, args.joint_limits)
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
    robot = _robot(args.robot, args.package_dir, args.sidecar, args.joint_limits) or footplan.Robot.saika3()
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
    except KeyboardInterrupt:
        # Ctrl-C: the core's searches were stopped; one line, the shell's status for SIGINT.
        print(f"{PROG}: interrupted", file=sys.stderr)
        return 130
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
