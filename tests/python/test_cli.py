"""The command line, run as a subprocess (``python -m footplan``)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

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
        ((), "required"),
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
    assert err.startswith("footplan: error: ") and err.count("\n") == 1 and "mesh_lines" in err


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
