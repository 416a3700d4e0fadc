"""Planning many scenes: :func:`plan_many` on all local cores, or on a Ray cluster.

The local backend is a parallel map in Rust (``footplan._core.plan_batch``: rayon threads, the
GIL released) over the core's planner; this module only loads the scenes, cuts the work into
chunks for the progress bar, and, for ``backend="ray"``, sends the chunks to Ray tasks that run
the same Rust call. Either way the results come back in input order, one per scene, with the
error message of a scene that could not be loaded or planned in place of a plan.
"""

from __future__ import annotations

import os
import sys
from typing import Any, Iterable, Iterator, List, NamedTuple, Optional, Sequence, Tuple, Union

from . import _core
from ._core import FootplanError, Plan, Robot, Scene

__all__ = ["BatchResult", "plan_many", "BACKENDS"]

BACKENDS = ("local", "ray")

SceneLike = Union[Scene, str, "os.PathLike[str]"]


class BatchResult(NamedTuple):
    """One scene's outcome: ``plan`` when it was planned (found or not), else ``error``."""

    index: int
    source: str
    plan: Optional[Plan]
    error: Optional[str]


def _load(item: SceneLike) -> Tuple[str, Optional[Scene], Optional[str]]:
    """(source label, scene or None, error or None) for a Scene, a path or a bundled name."""
    if isinstance(item, Scene):
        return (item.name or "", item, None)
    from . import scenes

    label = os.fspath(item)
    try:
        return (label, Scene.load(scenes.resolve(label)), None)
    except (FootplanError, OSError) as e:
        return (label, None, " ".join(str(e).split()))


def _chunks(n: int, size: int) -> Iterator[range]:
    for start in range(0, n, size):
        yield range(start, min(start + size, n))


class _Progress:
    """tqdm when installed, else a one-line counter; silent unless asked or on a terminal."""

    def __init__(self, total: int, enabled: Optional[bool]) -> None:
        if enabled is None:
            enabled = sys.stderr.isatty()
        self.enabled, self.total, self.done, self.bar = enabled, total, 0, None
        if enabled:
            try:
                from tqdm import tqdm

                self.bar = tqdm(total=total, unit="scene", file=sys.stderr)
            except ImportError:
                pass

    def update(self, n: int) -> None:
        self.done += n
        if self.bar is not None:
            self.bar.update(n)
        elif self.enabled:
            print(f"\rplanned {self.done}/{self.total}", end="", file=sys.stderr, flush=True)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
        elif self.enabled:
            print(file=sys.stderr)


def _ray_remote():
    import ray

    if not hasattr(ray, "remote"):  # a folder named ray on sys.path, not the package
        raise ImportError("ray is not installed")

    @ray.remote
    def plan_chunk(chunk: List[Scene], robot: Optional[Robot], options: dict) -> List[Tuple[Optional[Plan], Optional[str]]]:
        # One Ray task uses one CPU (Ray's default accounting): one Rust thread.
        return _core.plan_batch(chunk, robot, 1, **options)

    return ray, plan_chunk


def _plan_ray(scenes: List[Scene], robot: Optional[Robot], options: dict, chunk: int,
              progress: _Progress) -> List[Tuple[Optional[Plan], Optional[str]]]:
    try:
        ray, plan_chunk = _ray_remote()
    except ImportError as e:
        raise ImportError('backend="ray" needs Ray; install it with: pip install "footplan[ray]"') from e
    if not ray.is_initialized():
        ray.init()  # a local instance; connect to a cluster first with ray.init(address=...)
    refs = [plan_chunk.remote(scenes[r.start:r.stop], robot, options) for r in _chunks(len(scenes), chunk)]
    out: List[Tuple[Optional[Plan], Optional[str]]] = []
    for ref in refs:  # in submission order: deterministic
        part = ray.get(ref)
        out.extend(part)
        progress.update(len(part))
    return out


def plan_many(
    scenes: Iterable[SceneLike],
    robot: Optional[Robot] = None,
    *,
    workers: Optional[int] = None,
    backend: str = "local",
    progress: Optional[bool] = None,
    chunk_size: Optional[int] = None,
    **options: Any,
) -> List[BatchResult]:
    """Plan every scene with the same robot and options; results in input order.

    ``scenes`` holds :class:`Scene` objects, scene file paths or bundled scene names. The
    ``options`` are :func:`footplan.plan`'s keywords (checked once, before any planning: a bad
    option raises). A scene that cannot be loaded or planned does not stop the batch: its
    result carries the error message instead of a plan.

    ``backend="local"`` plans on ``workers`` Rust threads (None: one per core; never more than
    the scenes of a chunk, nor than 256) with the GIL released. ``backend="ray"`` sends chunks
    of scenes to Ray tasks (one CPU each), starting a local Ray instance unless ``ray.init`` was already called (``pip install "footplan[ray]"``).
    ``progress`` shows a progress bar (tqdm if installed) on stderr; None: only on a terminal.
    """
    if backend not in BACKENDS:
        raise FootplanError(f"backend must be one of {', '.join(repr(b) for b in BACKENDS)}, got {backend!r}")
    loaded = [_load(item) for item in scenes]
    ok = [i for i, (_, s, _) in enumerate(loaded) if s is not None]
    todo: List[Scene] = [loaded[i][1] for i in ok]  # type: ignore[misc]
    _core.plan_batch([], robot, workers, **options)  # checks the options and workers up front
    threads = workers or os.cpu_count() or 1
    chunk = chunk_size or max(16, 8 * threads)
    bar = _Progress(len(loaded), progress)
    bar.update(len(loaded) - len(todo))
    try:
        if backend == "ray":
            planned = _plan_ray(todo, robot, options, chunk, bar)
        else:
            planned = []
            for r in _chunks(len(todo), chunk):
                part = _core.plan_batch(todo[r.start:r.stop], robot, workers, **options)
                planned.extend(part)
                bar.update(len(part))
    finally:
        bar.close()
    results: List[Optional[Tuple[Optional[Plan], Optional[str]]]] = [None] * len(loaded)
    for i, res in zip(ok, planned):
        results[i] = res
    return [
        BatchResult(i, label, *(results[i] or (None, error)))
        for i, (label, _, error) in enumerate(loaded)
    ]


def rows(results: Sequence[BatchResult]) -> List[dict]:
    """One flat record per result, as ``footplan batch`` writes them (``plan`` is the plan
    JSON text, None on error)."""
    out = []
    for r in results:
        p = r.plan
        stats = p.stats if p is not None else {}
        out.append({
            "index": r.index,
            "source": r.source,
            "error": r.error,
            "found": None if p is None else p.found,
            "status": None if p is None else p.status,
            "cost": None if p is None else p.cost,
            "steps": None if p is None else max(len(p) - 2, 0) if p.found else 0,
            "nodes": stats.get("nodes"),
            "planning_time_ms": stats.get("planning_time_ms"),
            "plan": None if p is None else p.to_json(),
        })
    return out
