"""Plotting smoke tests (Agg backend)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

import footplan  # noqa: E402
from footplan import plot  # noqa: E402

from conftest import SCENES, boxed_in_scene  # noqa: E402


@pytest.fixture(autouse=True)
def _close():
    yield
    plt.close("all")


@pytest.mark.parametrize("posture", ["normal", "enhanced"])
@pytest.mark.parametrize("support", ["left", "right"])
def test_stepping_area_plot(robot, posture, support, tmp_path):
    area = footplan.stepping_area(robot, posture=posture, support=support)
    ax = plot.stepping_area(area)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert len(labels) >= 4  # the four classes, and the outlines
    assert ax.get_aspect() == 1.0
    out = tmp_path / "area.png"
    ax.figure.savefig(out)
    assert out.read_bytes()[:4] == b"\x89PNG"


def test_stepping_area_on_given_axes(robot):
    fig, (a, b) = plt.subplots(1, 2)
    assert plot.stepping_area(footplan.stepping_area(robot), ax=a, legend=False) is a
    assert plot.stepping_area(footplan.stepping_area(robot, posture="enhanced"), ax=b) is b


def test_plan_plot(tmp_path):
    scene = footplan.Scene.load(SCENES / "room20.json")
    p = footplan.plan(scene, mesh_lines=3)
    ax = plot.plan(p, scene)
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "best path" in labels and "start" in labels and "goal" in labels
    assert "left foot" in labels and "right foot" in labels
    assert len(ax.patches) >= len(scene.obstacles) + len(p.footsteps)
    assert ax.get_aspect() == 1.0
    out = tmp_path / "plan.png"
    ax.figure.savefig(out)
    assert out.stat().st_size > 1000


def test_plan_plot_without_alternatives_and_no_plan():
    scene = boxed_in_scene()
    p = footplan.plan(scene, mesh_lines=3, max_nodes=20000)
    ax = plot.plan(p, scene, alternatives=False)
    assert "no plan" in ax.get_title()


def test_type3_hatched():
    scene = footplan.Scene.load(SCENES / "fig14_type3.json")
    p = footplan.plan(scene, mesh_lines=3)
    ax = plot.plan(p, scene)
    types = scene.obstacle_types()
    assert 3 in types
    hatched = [patch for patch in ax.patches[: len(types)] if patch.get_hatch()]
    assert len(hatched) == types.count(3)


def _legend_inside_saved_figure(ax, tmp_path) -> bool:
    """Saves the figure as the README does (no bbox_inches) and tells whether the whole legend
    lies inside the image."""
    fig = ax.figure
    fig.savefig(tmp_path / "fig.png")  # draws: the layout engine has placed everything
    renderer = fig.canvas.get_renderer()
    box = ax.get_legend().get_window_extent(renderer)
    fig_box = fig.bbox
    return box.x0 >= fig_box.x0 - 0.5 and box.x1 <= fig_box.x1 + 0.5 and box.y0 >= fig_box.y0 - 0.5 \
        and box.y1 <= fig_box.y1 + 0.5


def test_plan_legend_not_cut_off(tmp_path):
    # The README's `plot.plan(result, scene).figure.savefig("room.png")` keeps its legend.
    scene = footplan.scenes.load("room20")
    ax = plot.plan(footplan.plan(scene), scene)
    assert _legend_inside_saved_figure(ax, tmp_path)


def test_area_legend_not_cut_off(robot, tmp_path):
    ax = plot.stepping_area(footplan.stepping_area(robot, posture="enhanced"))
    assert _legend_inside_saved_figure(ax, tmp_path)


def test_legend_of_a_plain_figure_is_cut_off(tmp_path):
    # The check above can fail: the same legend on axes of a figure without a layout engine
    # sticks out of the image.
    scene = footplan.scenes.load("room20")
    fig, ax = plt.subplots(figsize=(7, 7))
    plot.plan(footplan.plan(scene), scene, ax=ax)
    assert not _legend_inside_saved_figure(ax, tmp_path)


def test_title_counts_paths_in_words():
    scene = footplan.scenes.load("room20")
    p = footplan.plan(scene)
    title = plot.plan(p, scene).get_title()
    n = p.stats["paths"]
    assert f"{n} path{'' if n == 1 else 's'}," in title
