"""The 3-D view in a real headless Chromium (Debian's ``chromium``; ``.ci/browser.sh``
installs it): the page loads without console errors, and the screenshot shows the robot.

Without a browser the tests skip, unless ``FOOTPLAN_REQUIRE_BROWSER=1`` (CI) makes that a
failure."""

from __future__ import annotations

import os
import re
import shutil
import subprocess

import pytest

import footplan
from footplan import view as fv
from conftest import SCENES

BROWSER = shutil.which("chromium") or shutil.which("chromium-browser")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--window-size=1000,700", "--virtual-time-budget=3000"]


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    if BROWSER is None:
        if os.environ.get("FOOTPLAN_REQUIRE_BROWSER") == "1":
            pytest.fail("chromium is not installed (run .ci/browser.sh)")
        pytest.skip("chromium is not installed (run .ci/browser.sh)")
    scene = footplan.Scene.load(SCENES / "room20.json")
    out = tmp_path_factory.mktemp("view") / "room20.html"
    fv.view(footplan.plan(scene), scene, out, title="room20")
    return out


def chromium(*args):
    return subprocess.run([BROWSER, *FLAGS, *args], capture_output=True, text=True, timeout=120)


def test_page_loads_without_console_errors(page):
    r = chromium("--enable-logging=stderr", "--v=0", "--dump-dom", f"file://{page}#t=12")
    assert r.returncode == 0, r.stderr[-2000:]
    body = re.search(r"<body[^>]*>", r.stdout).group(0)
    assert 'data-ready="1"' in body, body
    assert "data-errors" not in body, body
    console = [line for line in r.stderr.splitlines() if ":CONSOLE" in line]
    assert console == [], console
    assert 'data-time="12.00"' in body


def test_page_reports_script_errors(tmp_path):
    # The same probes see an error when there is one: the test is not vacuous.
    if BROWSER is None:
        pytest.skip("chromium is not installed")
    bad = tmp_path / "bad.html"
    bad.write_text(fv._PAGE.replace("__TITLE__", "bad").replace("__DATA__", "{}"))
    r = chromium("--enable-logging=stderr", "--v=0", "--dump-dom", f"file://{bad}")
    assert any(":CONSOLE" in line for line in r.stderr.splitlines())


def test_screenshot_shows_the_robot(page, tmp_path):
    from PIL import Image

    r = chromium("--dump-dom", f"file://{page}#t=12")
    x, y = map(int, re.search(r'data-robot="(\d+),(\d+)"', r.stdout).groups())
    shot = tmp_path / "view.png"
    chromium(f"--screenshot={shot}", f"file://{page}#t=12")
    img = Image.open(shot).convert("RGB")
    background = (0xF4, 0xF4, 0xF0)
    box = [img.getpixel((i, j)) for i in range(x - 15, x + 16) for j in range(y - 15, y + 16)]
    robot_pixels = [p for p in box if sum(abs(a - b) for a, b in zip(p, background)) > 40]
    assert len(robot_pixels) > len(box) // 2, f"robot at ({x}, {y}) not drawn"
    if os.environ.get("FOOTPLAN_VIEW_PNG"):
        shutil.copy(shot, os.environ["FOOTPLAN_VIEW_PNG"])
