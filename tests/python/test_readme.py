"""The README's Python quick start runs as written."""

from __future__ import annotations

import os
import re

import matplotlib

matplotlib.use("Agg")

from conftest import ASSETS, REPO  # noqa: E402


def test_readme_python_blocks_run(tmp_path, monkeypatch, capsys):
    text = (REPO / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert blocks, "the README has Python examples"
    (tmp_path / "assets").symlink_to(ASSETS, target_is_directory=True)
    monkeypatch.chdir(tmp_path)
    namespace: dict = {}
    for block in blocks:
        exec(compile(block, "README.md", "exec"), namespace)  # noqa: S102 - our own README
    assert (tmp_path / "room.png").stat().st_size > 1000
    assert (tmp_path / "area.png").stat().st_size > 1000
    assert "True" in capsys.readouterr().out
    assert os.path.basename(os.getcwd()) == tmp_path.name
