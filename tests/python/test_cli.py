"""The command line, run as a subprocess (``python -m footplan``)."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

import footplan

from conftest import SCENES, boxed_in_scene, corridor_scene


def run(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "footplan", *map(str, args)], capture_output=True,
                          text=True, timeout=600, cwd=cwd, env=_env())


def _env():
    import os

    env = dict(os.environ)
    env["MPLBACKEND"] = "Agg"
    return env


@pytest.fixture()
def scene_file(tmp_path):
    f = tmp_path / "corridor.json"
    f.write_text(corridor_scene().to_json())
    return f


def assert_one_line_error(r, fragment=""):
    assert r.returncode == 2, (r.returncode, r.stdout, r.stderr)
    lines = r.stderr.splitlines()
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith("footplan: error: "), lines[0]
    assert fragment in lines[0], lines[0]


def test_plan_summary(scene_file):
    r = run("plan", scene_file, "--mesh-lines", 3)
    assert r.returncode == 0, r.stderr
    out = r.stdout
    for word in ("found: yes", "steps:", "cost:", "nodes:", "paths:", "planning time:"):
        assert word in out, out
    assert r.stderr == ""


def test_plan_json(scene_file):
    r = run("plan", scene_file, "--json", "--mesh-lines", 3, "--planner", "astar")
    assert r.returncode == 0, r.stderr
    doc = json.loads(r.stdout)
    assert doc["found"] is True and doc["planner"] == "astar"
    assert doc["cost"] == sum(s["cost"] for s in doc["footsteps"])


def test_plan_options(scene_file):
    r = run("plan", scene_file, "--json", "--search", "exhaustive", "--max-nodes", 100000,
            "--timeout-ms", 60000, "--mesh-lines", 3)
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["stats"]["mesh_lines"] == 3


def test_bundled_room(tmp_path):
    out = tmp_path / "room.png"
    r = run("plan", SCENES / "room20.json", "--mesh-lines", 3, "--plot", out)
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_bundled_room_by_name_from_any_folder(tmp_path):
    # The README's quick start: a bundled scene by name, from a folder without the repository.
    r = run("plan", "room20", "--plot", "room.png", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "room.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    by_path = run("plan", SCENES / "room20.json", "--json")
    by_name = run("plan", "room20", "--json", cwd=tmp_path)
    assert json.loads(by_name.stdout)["footsteps"] == json.loads(by_path.stdout)["footsteps"]


def test_unknown_scene_name_lists_the_bundled(tmp_path):
    assert_one_line_error(run("plan", "room99", cwd=tmp_path), "room20")


def test_scenes_lists_bundled(tmp_path):
    r = run("scenes", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    listed = [line.split()[0] for line in r.stdout.splitlines()]
    assert listed == footplan.scenes.names() and "room20" in listed


def test_bare_command_prints_usage():
    r = run()
    assert r.returncode == 2
    assert r.stderr.startswith("usage: footplan")
    for name in ("plan", "batch", "scenes", "area"):
        assert f"    {name} " in r.stderr, r.stderr


def test_version():
    r = run("--version")
    assert r.returncode == 0
    assert r.stdout.strip() == f"footplan {footplan.__version__}"


def test_help_states_defaults_rules_and_the_time_warning():
    text = " ".join(run("plan", "--help").stdout.split())
    d = footplan.PLAN_DEFAULTS
    assert f"odd integer >= 3" in text and f"(default: {d['mesh_lines']})" in text
    assert f"(default: {d['clearance']})" in text and f"(default: {d['goal_tolerance']})" in text
    assert f"(default: {d['max_nodes']})" in text
    assert "tens of seconds" in text  # astar / greedy
    for name in d:  # every core option has its flag
        assert "--" + name.replace("_", "-") in text, name


def test_area_help_states_the_cores_defaults():
    text = " ".join(run("area", "--help").stdout.split())
    d = footplan.AREA_DEFAULTS
    assert f"(default: {d['posture']})" in text and f"(default: {d['support']})" in text


def test_options_reach_the_planner(scene_file):
    args = ("--clearance", 0.06, "--goal-tolerance", 0.05, "--no-shortcut", "--no-merge-pivots")
    r = run("plan", scene_file, "--json", *args)
    assert r.returncode == 0, r.stderr
    want = footplan.plan(footplan.Scene.load(scene_file), clearance=0.06, goal_tolerance=0.05,
                         shortcut=False, merge_pivots=False)
    assert footplan.Plan.from_json(r.stdout).footsteps == want.footsteps


def test_even_mesh_lines_rejected(scene_file):
    assert_one_line_error(run("plan", scene_file, "--mesh-lines", 4), "odd integer >= 3")


def test_plot_names_are_checked_before_planning(scene_file, tmp_path):
    # Before: '.xyz' failed after the summary was printed, and a folder or a name without a
    # suffix was written as NAME.png while 'plot: NAME' was printed.
    before = sorted(tmp_path.iterdir())
    for name, fragment in (("out.xyz", "image suffix"), ("noext", "image suffix"), ("", "is a folder")):
        r = run("plan", scene_file, "--mesh-lines", 3, "--plot", tmp_path / name if name else tmp_path)
        assert_one_line_error(r, fragment)
        assert r.stdout == "", r.stdout
    assert sorted(tmp_path.iterdir()) == before


def test_plot_into_missing_folder_fails_before_planning(scene_file, tmp_path):
    r = run("plan", scene_file, "--plot", tmp_path / "no" / "such" / "plan.png")
    assert_one_line_error(r, "does not exist")
    assert r.stdout == ""  # nothing planned, nothing printed


def _scene_folder(tmp_path):
    folder = tmp_path / "rooms"
    folder.mkdir()
    for name in ("fig13_room", "room20"):
        (folder / f"{name}.json").write_text(footplan.scenes.load(name).to_json())
    (folder / "broken.json").write_text('{"start": ')
    return folder


def test_batch_jsonl(tmp_path):
    folder = _scene_folder(tmp_path)
    out = tmp_path / "plans.jsonl"
    r = run("batch", folder, "--out", out, "--workers", 2, "--mesh-lines", 3)
    assert r.returncode == 1, r.stderr  # one scene could not be read
    rows = [json.loads(line) for line in out.read_text().splitlines()]
    assert [os.path.basename(row["source"]) for row in rows] == ["broken.json", "fig13_room.json", "room20.json"]
    assert rows[0]["error"] and "invalid scene JSON" in rows[0]["error"] and rows[0]["plan"] is None
    for row in rows[1:]:
        assert row["error"] is None and row["found"] is True
        scene = footplan.Scene.load(row["source"])
        assert footplan.Plan.from_dict(row["plan"]).footsteps == footplan.plan(scene, mesh_lines=3).footsteps
    assert "scenes: 3, found: 2" in r.stdout


def test_batch_glob_and_parquet(tmp_path):
    pq = pytest.importorskip("pyarrow.parquet")
    folder = _scene_folder(tmp_path)
    out = tmp_path / "plans.parquet"
    r = run("batch", str(folder / "*_*.json"), "--out", out)
    assert r.returncode == 0, r.stderr
    table = pq.read_table(out).to_pylist()
    assert [os.path.basename(t["source"]) for t in table] == ["fig13_room.json"]
    assert table[0]["error"] is None and table[0]["cost"] == footplan.Plan.from_json(table[0]["plan"]).cost


def test_batch_checks_the_output_first(tmp_path):
    folder = _scene_folder(tmp_path)
    assert_one_line_error(run("batch", folder, "--out", tmp_path / "none" / "p.jsonl"), "does not exist")
    assert_one_line_error(run("batch", folder, "--out", tmp_path / "p.csv"), ".jsonl or .parquet")
    assert_one_line_error(run("batch", tmp_path / "nothing*.json", "--out", tmp_path / "p.jsonl"), "no scene files")


def test_no_plan_exits_1(tmp_path):
    f = tmp_path / "wall.json"
    f.write_text(boxed_in_scene().to_json())
    r = run("plan", f, "--mesh-lines", 3, "--max-nodes", 20000)
    assert r.returncode == 1, (r.stdout, r.stderr)
    assert "found: no" in r.stdout
    r = run("plan", f, "--json", "--mesh-lines", 3, "--max-nodes", 20000)
    assert r.returncode == 1
    assert json.loads(r.stdout)["found"] is False


def test_plan_plot(scene_file, tmp_path):
    out = tmp_path / "plan.png"
    r = run("plan", scene_file, "--mesh-lines", 3, "--plot", out)
    assert r.returncode == 0, r.stderr
    assert out.stat().st_size > 1000
    assert out.read_bytes()[:4] == b"\x89PNG"


def test_area(tmp_path):
    out = tmp_path / "area.png"
    r = run("area", "--posture", "enhanced", "--support", "right", "--plot", out)
    assert r.returncode == 0, r.stderr
    assert "max step length" in r.stdout and "gap" in r.stdout
    assert out.read_bytes()[:4] == b"\x89PNG"


@pytest.mark.parametrize(
    "args, fragment",
    [
        (("fly",), "invalid choice"),
        (("plan",), "SCENE"),
        (("plan", "x.json", "--mesh-lines", "zero"), "--mesh-lines"),
        (("plan", "x.json", "--mesh-lines", "-3"), "--mesh-lines"),
        (("plan", "x.json", "--planner", "dijkstra"), "invalid choice"),
        (("plan", "x.json", "--bogus"), "unrecognized arguments"),
        (("area", "--posture", "crouched"), "invalid choice"),
    ],
)
def test_usage_errors(args, fragment):
    assert_one_line_error(run(*args), fragment)


def test_missing_scene_file(tmp_path):
    missing = tmp_path / "missing.json"
    r = run("plan", missing)
    assert_one_line_error(r, str(missing))


def test_bad_json(tmp_path):
    f = tmp_path / "bad.json"
    f.write_text('{"start": {"x": 0, "y": 0},\n "goal": ')
    assert_one_line_error(run("plan", f), "invalid scene JSON")


def test_invalid_scene(tmp_path):
    f = tmp_path / "bad.json"
    f.write_text('{"start": {"x": 0, "y": 0}, "goal": {"x": 1, "y": 0}, "obstacles": [{"id": 7, "corners": [[2,0],[3,0],[3,1]], "height": 1}]}')
    assert_one_line_error(run("plan", f), "obstacles[0] (id 7).corners")


def test_start_blocked(tmp_path):
    f = tmp_path / "blocked.json"
    f.write_text(json.dumps({"start": {"x": 0, "y": 0}, "goal": {"x": 3, "y": 0}, "obstacles": [
        {"id": 4, "corners": [[-0.1, -0.3], [0.1, -0.3], [0.1, 0.3], [-0.1, 0.3]], "height": 0.3}]}))
    assert_one_line_error(run("plan", f), "start")


def test_bad_robot_file(tmp_path, scene_file):
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'><link name='a'/>")
    assert_one_line_error(run("plan", scene_file, "--robot", bad), "URDF")
    assert_one_line_error(run("area", "--robot", tmp_path / "none.urdf"), "none.urdf")


def test_unwritable_plot(scene_file, tmp_path):
    r = run("plan", scene_file, "--mesh-lines", 3, "--plot", tmp_path / "no" / "such" / "dir" / "p.png")
    assert_one_line_error(r)


def test_help():
    r = run("--help")
    assert r.returncode == 0 and "plan" in r.stdout
    r = run("plan", "--help")
    assert r.returncode == 0 and "--mesh-lines" in r.stdout


def test_console_script_entry_point():
    from importlib.metadata import entry_points

    eps = entry_points()
    scripts = eps.select(group="console_scripts") if hasattr(eps, "select") else eps["console_scripts"]
    assert any(ep.name == "footplan" and ep.value == "footplan.cli:main" for ep in scripts)


def test_main_in_process(scene_file, capsys):
    from footplan.cli import main

    assert main(["plan", str(scene_file), "--mesh-lines", "3"]) == 0
    assert "found: yes" in capsys.readouterr().out
    assert main(["plan", str(scene_file), "--mesh-lines", "4"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("footplan: error: ") and err.count("\n") == 1 and "--mesh-lines" in err


def test_closed_pipe_is_not_an_error(scene_file, capsys, monkeypatch):
    # `footplan plan ... | head`: the reader closes the pipe early. No error line, the
    # conventional SIGPIPE status.
    from footplan import cli

    class ClosedPipe:
        def write(self, _text):
            raise BrokenPipeError(32, "Broken pipe")

        def flush(self):
            raise BrokenPipeError(32, "Broken pipe")

    monkeypatch.setattr(sys, "stdout", ClosedPipe())
    assert cli.main(["plan", str(scene_file), "--json"]) == 141
    assert capsys.readouterr().err == ""


def test_json_is_streamed_and_equals_to_json(scene_file):
    r = run("plan", scene_file, "--json")
    assert r.returncode == 0, r.stderr
    plan = footplan.plan(footplan.Scene.load(scene_file))
    got, want = json.loads(r.stdout), json.loads(plan.to_json())
    # Everything but the clock is the same plan.
    for doc in (got, want):
        doc["stats"].pop("planning_time_ms")
    assert got == want
    assert r.stdout.endswith("}\n") and r.stdout.count("\n") == 1


def test_write_json_in_pieces_equals_to_json():
    import io

    plan = footplan.plan(footplan.scenes.load("room20"))

    class Pieces(io.StringIO):
        calls = 0

        def write(self, s):
            Pieces.calls += 1
            return super().write(s)

    out = Pieces()
    plan.write_json(out)
    assert out.getvalue() == plan.to_json()
    assert Pieces.calls >= 1


def test_ctrl_c_stops_planning_with_one_line_and_status_130(tmp_path):
    # A long plan, interrupted: one line on stderr, exit 130, within a second (issue 12,
    # finding 8; the core stops within one budget check, the CLI polls every 20 ms).
    import signal
    import time

    # The lattice A* proving its optimum over a 20 m trip through 64 pillars: minutes of
    # search. (room20's proof takes about 3 s on a fast machine: too close to the wait.)
    pillars = [
        {"id": 1 + 8 * i + j, "height": 1.0,
         "corners": [[x - 0.2, y - 0.2], [x + 0.2, y - 0.2], [x + 0.2, y + 0.2], [x - 0.2, y + 0.2]]}
        for i in range(8) for j in range(8)
        for x, y in [(1.75 + 1.5 * i, 1.75 + 1.5 * j)]
    ]
    scene = tmp_path / "pillars.json"
    scene.write_text(json.dumps({"start": {"x": 0.3, "y": 0.3, "theta": 0.0}, "goal": {"x": 14.7, "y": 14.7},
                                 "obstacles": pillars}))
    # Ctrl-C as at a terminal: a suite started in the background (`cmd &` without job control)
    # passes SIGINT on ignored, and Python then installs no handler for it; so the command line
    # runs under Python's own handler, as `python -m footplan` at a terminal does.
    code = ("import signal, sys\n"
            "signal.signal(signal.SIGINT, signal.default_int_handler)\n"
            "from footplan.cli import main\n"
            "sys.exit(main(sys.argv[1:]))\n")
    p = subprocess.Popen([sys.executable, "-c", code, "plan", str(scene), "--planner", "astar",
                          "--max-nodes", "100000000"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=_env())
    time.sleep(2.0)
    assert p.poll() is None, "the plan ended before Ctrl-C: nothing was measured"
    sent = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    took = time.monotonic() - sent
    assert p.returncode == 130, (p.returncode, err)
    assert err.strip().splitlines() == ["footplan: interrupted"], err
    assert took < 1.0, took


def test_package_dir_needs_a_robot(scene_file):
    assert_one_line_error(run("plan", scene_file, "--package-dir", "/tmp"), "--package-dir needs --robot")
    assert_one_line_error(run("plan", scene_file, "--sidecar", "x.json"), "--sidecar needs --robot")
    assert_one_line_error(run("plan", scene_file, "--joint-limits", "ignore"), "--joint-limits needs --robot")


def _peak_rss_kib(args, out):
    """Runs the command line in a fresh interpreter, stdout to `out`; its exit status and peak RSS."""
    # VmHWM, not ru_maxrss: Linux keeps ru_maxrss across fork and exec, so a child of a big
    # pytest process would report the parent's peak.
    code = (
        "import sys\n"
        "from footplan.cli import main\n"
        "rc = main(sys.argv[1:])\n"
        "sys.stdout.flush()\n"
        "hwm = [l for l in open('/proc/self/status') if l.startswith('VmHWM:')][0].split()[1]\n"
        "print(hwm, file=sys.stderr)\n"
        "sys.exit(rc)\n"
    )
    with open(out, "w") as f:
        r = subprocess.run([sys.executable, "-c", code, *map(str, args)], stdout=f, stderr=subprocess.PIPE, text=True)
    return r.returncode, int(r.stderr.strip().splitlines()[-1])


def test_json_output_costs_no_memory_in_proportion_to_its_size(tmp_path):
    # Issue 12, finding 5: --json built the text in memory several times over (9.6 GB for a
    # 536 MB plan). Streamed, the JSON adds a small fraction of its size to the peak.
    scene = tmp_path / "far.json"
    scene.write_text('{"start":{"x":0,"y":0,"theta":0},"goal":{"x":30000,"y":0},"obstacles":[]}')
    rc, plain = _peak_rss_kib(["plan", scene], tmp_path / "plain.txt")
    assert rc == 0
    rc, streamed = _peak_rss_kib(["plan", scene, "--json"], tmp_path / "plan.json")
    assert rc == 0
    size = (tmp_path / "plan.json").stat().st_size
    assert size > 15e6
    assert (streamed - plain) * 1024 < 0.25 * size, (plain, streamed, size)


def test_astar_memory_grows_by_its_documented_bytes_per_state(tmp_path):
    # docs/guide.md: about 110 bytes per generated state; 200 is the bound tested.
    scene = tmp_path / "far.json"
    scene.write_text(
        '{"start":{"x":0,"y":0,"theta":0},"goal":{"x":900000,"y":0},'
        '"obstacles":[{"id":1,"corners":[[1,-0.3],[1.3,-0.3],[1.3,0.3],[1,0.3]],"height":1}]}'
    )
    peaks = {}
    for n in (50_000, 600_000):
        rc, peaks[n] = _peak_rss_kib(["plan", scene, "--planner", "astar", "--max-nodes", n], tmp_path / "out.txt")
        assert rc == 1  # budget exhausted: no plan
    per_state = (peaks[600_000] - peaks[50_000]) * 1024 / 550_000
    assert 20 < per_state < 200, (per_state, peaks)


def test_chapter_flag_is_the_chapters_own_tree(tmp_path):
    # --chapter = --no-shortcut --no-merge-pivots --no-widen --no-fallback, an explicit flag wins.
    room = SCENES / "room20.json"
    chapter = json.loads(run("plan", room, "--chapter", "--search", "exhaustive", "--json").stdout)
    want = footplan.plan(footplan.Scene.load(room), search="exhaustive", shortcut=False, merge_pivots=False,
                         widen=False, fallback=False)
    assert [f["x"] for f in chapter["footsteps"]] == [f.x for f in want.footsteps]
    assert chapter["stats"]["nodes"] == want.stats["nodes"]
    assert chapter["stats"]["method"] == "tree"
    # A walled-in goal: the chain proves it enclosed; without the fallback the tree just finds none,
    # and says so.
    boxed = tmp_path / "boxed.json"
    boxed.write_text(boxed_in_scene().to_json())
    enclosed = json.loads(run("plan", boxed, "--json").stdout)
    bare = json.loads(run("plan", boxed, "--no-fallback", "--json").stdout)
    assert enclosed["status"] == "enclosed" and "reason" in enclosed
    assert bare["status"] == "no_path" and "the fallback to the route-guided walks and the A* is off" in bare["reason"]


def test_an_empty_robot_path_is_an_error_not_the_bundled_robot():
    # '--robot "$URDF"' with URDF unset must not plan for another robot.
    assert_one_line_error(run("plan", "room20", "--robot", ""), "--robot needs a URDF path")
