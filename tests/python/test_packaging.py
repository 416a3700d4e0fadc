"""What the installed package carries: metadata, one version, type stubs, bundled scenes."""

from __future__ import annotations

import importlib.metadata as md
import re
import sys
from pathlib import Path

import pytest

import footplan

from conftest import REPO, SCENES

PKG = Path(footplan.__file__).resolve().parent


def _cargo_version() -> str:
    text = (REPO / "Cargo.toml").read_text()
    section = text[text.index("[workspace.package]"):]
    return re.search(r'^version = "([^"]+)"', section, flags=re.M).group(1)


def test_one_version():
    assert footplan.__version__ == md.version("footplan") == _cargo_version()
    pyproject = (REPO / "pyproject.toml").read_text()
    assert 'dynamic = ["version"]' in pyproject
    assert not re.search(r"^version\s*=", pyproject, flags=re.M)


def test_metadata_is_complete():
    meta = md.metadata("footplan")
    assert meta["License-Expression"] == "MIT OR Apache-2.0"
    classifiers = meta.get_all("Classifier")
    assert "Typing :: Typed" in classifiers
    assert not any(c.startswith("License ::") for c in classifiers)  # the expression says it
    assert meta["Author"] or meta["Author-email"]
    assert meta["Keywords"]
    assert meta.get_all("Project-URL")
    extras = set(meta.get_all("Provides-Extra"))
    assert {"plot", "ray", "progress", "parquet", "test"} <= extras


def test_license_files_ship():
    for name in ("LICENSE-MIT", "LICENSE-APACHE"):
        assert (REPO / name).is_file()
    names = {Path(str(p)).name for p in md.files("footplan") or []}
    if "LICENSE-MIT" not in names:  # an editable install lists no license files
        pytest.skip("not an installed wheel")
    assert {"LICENSE-MIT", "LICENSE-APACHE"} <= names


def test_typed():
    assert (PKG / "py.typed").is_file()
    stubs = (PKG / "_core.pyi").read_text()
    for name in ("PLAN_DEFAULTS", "def plan(", "def plan_batch(", "def from_json", "def footsteps_table"):
        assert name in stubs, name


def test_bundled_scenes_are_package_data():
    assert footplan.scenes.path("room20").parent == PKG / "scenes"
    # Every scene of the repository's assets/scenes is bundled (the folder links to them).
    assert sorted(p.stem for p in SCENES.glob("*.json")) == footplan.scenes.names()
    for name in footplan.scenes.names():
        assert footplan.scenes.load(name) == footplan.Scene.load(SCENES / f"{name}.json")


def test_bundled_robot_is_inside_the_crate():
    crate = REPO / "crates" / "footplan-core"
    for name in ("saika3.urdf", "saika3.footplan.json"):
        assert (crate / "assets" / name).is_file() and not (crate / "assets" / name).is_symlink()
    source = (crate / "src" / "robot" / "mod.rs").read_text()
    assert "../../../../assets/" not in source  # nothing outside the crate is embedded


def test_release_profile_ships_stripped():
    text = (REPO / "Cargo.toml").read_text()
    release = text[text.index("[profile.release]"):].split("\n[", 1)[0]
    settings = [line.split("=")[0].strip() for line in release.splitlines()[1:] if "=" in line and not line.startswith("#")]
    assert "strip = true" in release and "debug" not in settings


@pytest.mark.skipif(sys.platform != "linux", reason="the extension's symbols are checked on Linux")
def test_extension_is_the_abi3_module():
    core = next(PKG.glob("_core*.so"), None)
    if core is None:
        pytest.skip("extension not beside the package (editable install)")
    assert ".abi3." in core.name or core.name == "_core.so"
