"""The scenes bundled with footplan, by name.

>>> import footplan.scenes
>>> "room20" in footplan.scenes.names()
True
>>> len(footplan.scenes.load("room20"))
20

The JSON files ship inside the package (``footplan/scenes/*.json``), so these work from any
directory after ``pip install``. The command line accepts the same names wherever it takes a
scene file: ``footplan plan room20``.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import List, Union

from .._core import Scene, SceneError

__all__ = ["names", "path", "load", "resolve"]

_HERE = Path(__file__).resolve().parent


def names() -> List[str]:
    """Names of the bundled scenes, sorted (the file names without ``.json``)."""
    return sorted(p.stem for p in _HERE.glob("*.json"))


def path(name: str) -> Path:
    """The file of bundled scene ``name``; raises SceneError listing the names if unknown."""
    if name in names():
        return _HERE / f"{name}.json"
    raise SceneError(f"unknown bundled scene '{name}' (bundled: {', '.join(names())})")


def load(name: str) -> Scene:
    """Bundled scene ``name`` as a :class:`footplan.Scene`."""
    return Scene.load(path(name))


def resolve(spec: Union[str, "os.PathLike[str]"]) -> Path:
    """A scene file from a path or a bundled scene's name.

    An existing file wins; otherwise a bare name (no directory part, no ``.json``) must be a
    bundled scene's (SceneError listing them if not); any other path is returned as given, for
    the loader to report.
    """
    p = Path(spec)
    if p.is_file():
        return p
    text = os.fspath(spec)
    if os.sep not in text and "/" not in text and "." not in text:
        if text in names():
            return path(text)
        raise SceneError(f"no scene file '{text}' and no bundled scene of that name (bundled: {', '.join(names())})")
    return p
