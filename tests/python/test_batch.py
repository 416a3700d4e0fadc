"""Batches: footplan.plan_many on local cores and on Ray, equal to planning one by one."""

from __future__ import annotations

import pytest

import footplan

from conftest import boxed_in_scene
from test_plan import _random_rooms


def _key(p: footplan.Plan):
    """What must not depend on how the batch ran (the timing does)."""
    return (p.found, p.status, p.cost, p.footsteps, p.paths, p.stats["nodes"], p.stats["expanded"])


@pytest.fixture(scope="module")
def rooms():
    return _random_rooms(24, seed=7) + [footplan.scenes.load(n) for n in footplan.scenes.names()]


def test_plan_many_equals_one_by_one_in_order(rooms):
    one_by_one = [footplan.plan(s, mesh_lines=3) for s in rooms]
    for workers in (1, 2, None):
        results = footplan.plan_many(rooms, workers=workers, mesh_lines=3, progress=False, chunk_size=5)
        assert [r.index for r in results] == list(range(len(rooms)))
        assert all(r.error is None for r in results)
        assert [_key(r.plan) for r in results] == [_key(p) for p in one_by_one]


def test_errors_are_a_column_not_an_abort(tmp_path):
    broken = tmp_path / "broken.json"
    broken.write_text('{"start": {"x": 0, "y": 0}, "goal": ')
    blocked = footplan.Scene(start=(0, 0), goal=(3, 0),
                             obstacles=[([[-0.1, -0.3], [0.1, -0.3], [0.1, 0.3], [-0.1, 0.3]], 0.3)])
    items = ["room20", broken, tmp_path / "missing.json", blocked, boxed_in_scene(), "no_such_room"]
    results = footplan.plan_many(items, mesh_lines=3, max_nodes=20000, progress=False)
    assert [r.source for r in results][:3] == ["room20", str(broken), str(tmp_path / "missing.json")]
    assert results[0].plan.found and results[0].error is None
    assert "invalid scene JSON" in results[1].error and results[1].plan is None
    assert "missing.json" in results[2].error
    assert "start" in results[3].error  # planned, rejected by the core: the start is blocked
    assert results[4].plan is not None and not results[4].plan.found and results[4].error is None
    assert "bundled" in results[5].error


def test_options_are_checked_before_planning():
    with pytest.raises(footplan.PlanError, match="planner must be one of"):
        footplan.plan_many(["room20"], planner="dijkstra", progress=False)
    with pytest.raises(footplan.PlanError, match="mesh_lines"):
        footplan.plan_many(["room20"], mesh_lines=4, progress=False)
    with pytest.raises(footplan.PlanError, match="workers"):
        footplan.plan_many(["room20"], workers=0, progress=False)
    # A negative count is the same typed error, not Python's OverflowError.
    with pytest.raises(footplan.PlanError, match="workers must be at least 1, got -1"):
        footplan.plan_many(["room20"], workers=-1, progress=False)


def test_a_huge_worker_count_starts_no_more_threads_than_scenes():
    import time

    started = time.perf_counter()
    results = footplan.plan_many(["room20"], workers=100_000, mesh_lines=3, progress=False)
    assert results[0].plan is not None and results[0].plan.found
    # Starting 100,000 threads would take minutes; one scene gets one.
    assert time.perf_counter() - started < 10.0
    with pytest.raises(footplan.FootplanError, match="backend"):
        footplan.plan_many(["room20"], backend="dask", progress=False)


def test_progress_counter_without_tqdm(monkeypatch, capsys):
    import builtins

    real_import = builtins.__import__

    def no_tqdm(name, *args, **kwargs):
        if name == "tqdm":
            raise ImportError("no tqdm here")
        return real_import(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_tqdm)
    footplan.plan_many(["room20", "fig13_room"], progress=True, chunk_size=1)
    assert "planned 2/2" in capsys.readouterr().err


def test_ray_backend_equals_local(rooms):
    ray = pytest.importorskip("ray")
    if not hasattr(ray, "init"):  # e.g. Ray's own /tmp/ray folder seen as a namespace package
        pytest.skip("ray is not installed")
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    try:
        local = footplan.plan_many(rooms, mesh_lines=3, progress=False)
        remote = footplan.plan_many(rooms, backend="ray", mesh_lines=3, progress=False, chunk_size=4)
    finally:
        ray.shutdown()
    assert [r.index for r in remote] == [r.index for r in local]
    assert [_key(r.plan) for r in remote] == [_key(r.plan) for r in local]


def test_progress_bar_with_tqdm(capsys):
    pytest.importorskip("tqdm")
    footplan.plan_many(["room20", "fig13_room"], progress=True, chunk_size=1)
    assert "2/2" in capsys.readouterr().err
    footplan.plan_many(["room20"], progress=False)
    assert capsys.readouterr().err == ""
