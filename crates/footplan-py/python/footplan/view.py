"""A walking plan in 3-D and as an animated 2-D plot.

:func:`view` writes one self-contained HTML file (no network, no libraries: a small canvas-2D
perspective renderer is inlined) in which the robot's URDF collision boxes walk the plan, with
the obstacles extruded to their heights, the footsteps, the swing arcs and the CoM and ZMP
traces, played back in time. :func:`walk_gif` draws the top view with the CoM and ZMP traces as
an animated GIF (matplotlib + pillow).

This file is over 400 lines because the page's renderer (HTML, CSS and JavaScript) lives in it
as one string, so that the wheel needs no package data.

>>> import footplan, footplan.view
>>> scene = footplan.Scene.from_json('{"start":{"x":0,"y":0},"goal":{"x":0.6,"y":0},"obstacles":[]}')
>>> walk = footplan.view.timed(footplan.plan(scene), scene)
>>> walk.checks["zmp_excursions"]
0
>>> callable(footplan.view)  # footplan.view(plan, scene, "view.html") writes the page
True
"""

from __future__ import annotations

import json
import math
import os
import sys
import types
from typing import Any, Dict, List, Optional, Union

import numpy as np

from . import _core

__all__ = ["timed", "view", "view_html", "walk_gif", "plan_from_json"]

PathLike = Union[str, "os.PathLike[str]"]


def timed(plan, scene=None, robot=None, **options):
    """Times ``plan`` and builds its walking pattern (see ``footplan._core.timed``): a ``Walk``."""
    return _core.timed(plan, scene, robot, **options)


def plan_from_json(text: str):
    """A Plan read back from its JSON (``Plan.to_json()``, ``footplan plan --json``): ``Plan.from_json``."""
    return _core.Plan.from_json(text)


def _plan_timed(self, scene=None, robot=None, **options):
    """``plan.timed(scene=None, robot=None, **options)``: the walking pattern of this plan."""
    return _core.timed(self, scene, robot, **options)


def _install_plan_timed() -> bool:
    """Adds ``Plan.timed`` when the extension type accepts new attributes."""
    if hasattr(_core.Plan, "timed"):
        return True
    try:
        setattr(_core.Plan, "timed", _plan_timed)
    except (TypeError, AttributeError):
        return False
    return True


PLAN_TIMED = _install_plan_timed()


def _round(a: Any, digits: int = 4) -> Any:
    return np.round(np.asarray(a, dtype=float), digits).tolist()


def _scene_data(scene) -> List[Dict[str, Any]]:
    if scene is None:
        return []
    types = scene.obstacle_types()
    return [
        {"id": o["id"], "corners": o["corners"], "height": o["height"], "type": int(t)}
        for o, t in zip(scene.obstacles, types)
    ]


def view_data(walk, scene=None, stride: int = 5) -> Dict[str, Any]:
    """Everything the page draws, as plain JSON-able data (the robot every ``stride`` samples)."""
    arrays = walk.arrays()
    frames = walk.link_frames(stride)
    timed_json = json.loads(walk.to_json(samples=False))
    swings = []
    for s in timed_json["steps"]:
        k0 = int(round(s["lift_off"] / walk.dt))
        k1 = int(round(s["touch_down"] / walk.dt))
        foot = arrays["left" if s["foot"] == "left" else "right"][k0 : k1 + 1 : 2, :3]
        swings.append({"foot": s["foot"], "points": _round(foot), "type": s["swing"]["type"]})
    mats = np.asarray(frames["frames"])[:, :, :3, :]  # (k, L, 3, 4): rotation and translation
    step = max(1, stride)
    return {
        "format": "footplan.view/1",
        "duration": walk.duration,
        "dt": walk.dt * stride,
        "foot": timed_json["foot"],
        "obstacles": _scene_data(scene),
        "contacts": [
            {"foot": c["foot"], "x": c["pose"]["x"], "y": c["pose"]["y"], "theta": c["pose"]["theta"],
             "t_on": c["t_on"], "t_off": c["t_off"]}
            for c in timed_json["contacts"]
        ],
        "swings": swings,
        "com": _round(arrays["com"][::step]),
        "zmp": _round(arrays["zmp"][::step]),
        "links": frames["links"],
        "boxes": [[[_round(np.asarray(m)[:3, :]), _round(s)] for m, s in boxes] for boxes in frames["boxes"]],
        "frames": _round(mats.reshape(mats.shape[0], mats.shape[1], 12)),
        "checks": walk.checks,
    }


def view_html(walk, scene=None, stride: int = 5, title: str = "footplan walk") -> str:
    """The self-contained HTML page of :func:`view` as a string."""
    data = json.dumps(view_data(walk, scene, stride), separators=(",", ":"))
    # "</" must not appear inside the inline script.
    data = data.replace("</", "<\\/")
    safe_title = title.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    return _PAGE.replace("__TITLE__", safe_title).replace("__DATA__", data)


def view(plan_or_walk, scene=None, out: PathLike = "view.html", robot=None, stride: int = 5,
         title: Optional[str] = None, **options) -> str:
    """Writes the 3-D playback of a plan (or of a ``Walk``) to ``out``; returns the path.

    ``scene`` supplies the obstacles; ``options`` go to :func:`timed` when a plan is given.
    """
    walk = plan_or_walk if isinstance(plan_or_walk, _core.Walk) else timed(plan_or_walk, scene, robot, **options)
    text = view_html(walk, scene, stride, title or "footplan walk")
    with open(out, "w", encoding="utf-8") as f:
        f.write(text)
    return os.fspath(out)


def walk_gif(plan_or_walk, scene=None, out: PathLike = "walk.gif", robot=None, fps: int = 10,
             speed: float = 4.0, dpi: int = 70, **options) -> str:
    """An animated top view: obstacles, footprints as they are placed, the support polygon,
    the CoM and ZMP traces; ``speed`` times real time at ``fps`` frames per second."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from matplotlib.animation import FuncAnimation, PillowWriter
        from matplotlib.patches import Polygon
    except ImportError as e:  # pragma: no cover - exercised only without matplotlib
        raise ImportError('footplan.view.walk_gif needs matplotlib and pillow: pip install "footplan[plot]" pillow') from e
    walk = plan_or_walk if isinstance(plan_or_walk, _core.Walk) else timed(plan_or_walk, scene, robot, **options)
    a = walk.arrays()
    t, com, zmp, zref = a["t"], a["com"], a["zmp"], a["zmp_ref"]
    foot = json.loads(walk.to_json(samples=False))["foot"]
    length, width = foot["length"], foot["width"]
    fig, ax = plt.subplots(figsize=(6.4, 5.2))
    ax.set_aspect("equal")
    for o in _scene_data(scene):
        colour = {1: "#9ecae1", 2: "#6b6b6b", 3: "#c9a27e"}.get(o["type"], "#888888")
        ax.add_patch(Polygon(o["corners"], closed=True, fc=colour, ec="k", lw=0.5))
    pts = np.vstack([com[:, :2], a["left"][:, :2], a["right"][:, :2]])
    pad = 0.3
    ax.set_xlim(pts[:, 0].min() - pad, pts[:, 0].max() + pad)
    ax.set_ylim(pts[:, 1].min() - pad, pts[:, 1].max() + pad)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    (com_line,) = ax.plot([], [], "-", color="#2ca02c", lw=1.5, label="CoM")
    (zmp_line,) = ax.plot([], [], "-", color="#d62728", lw=0.8, label="ZMP")
    (ref_line,) = ax.plot([], [], ":", color="#555555", lw=0.8, label="ZMP reference")
    left_patch = Polygon(np.zeros((4, 2)), closed=True, fc="#1f5fbf", alpha=0.7)
    right_patch = Polygon(np.zeros((4, 2)), closed=True, fc="#c0392b", alpha=0.7)
    ax.add_patch(left_patch)
    ax.add_patch(right_patch)
    ax.legend(loc="upper left", fontsize=8)
    title = ax.set_title("")

    def corners(s):
        x, y, _, th = s
        c, sn = math.cos(th), math.sin(th)
        return [(x + c * dx - sn * dy, y + sn * dx + c * dy)
                for dx, dy in ((length / 2, -width / 2), (length / 2, width / 2),
                               (-length / 2, width / 2), (-length / 2, -width / 2))]

    placed = [0]  # contacts drawn so far (they are in order of touch-down)

    def draw(k):
        k = min(int(k), len(t) - 1)
        com_line.set_data(com[: k + 1, 0], com[: k + 1, 1])
        zmp_line.set_data(zmp[: k + 1, 0], zmp[: k + 1, 1])
        ref_line.set_data(zref[: k + 1, 0], zref[: k + 1, 1])
        for patch, sole in ((left_patch, a["left"][k]), (right_patch, a["right"][k])):
            patch.set_xy(corners(sole))
            patch.set_alpha(0.8 if sole[2] <= 1e-9 else 0.3)
        while placed[0] < len(a["contact_time"]) and a["contact_time"][placed[0]][0] <= t[k]:
            c = a["contact_pose"][placed[0]]
            ax.add_patch(Polygon(corners((c[0], c[1], 0.0, c[2])), closed=True, fill=False, ec="#444444", lw=0.5))
            placed[0] += 1
        title.set_text(f"t = {t[k]:5.2f} s")
        return com_line, zmp_line, ref_line, left_patch, right_patch, title

    step = max(1, int(round(speed / (fps * walk.dt))))
    ks = list(range(0, len(t), step)) + [len(t) - 1]
    anim = FuncAnimation(fig, draw, frames=ks, blit=False)
    anim.save(os.fspath(out), writer=PillowWriter(fps=fps), dpi=dpi)
    plt.close(fig)
    return os.fspath(out)


def add_cli_arguments(p) -> None:
    """The arguments of ``footplan view`` (called by :mod:`footplan.cli`)."""
    p.add_argument("input", metavar="PLAN_OR_SCENE",
                   help="plan JSON (footplan plan --json) or a scene JSON to plan first")
    p.add_argument("-o", "--output", metavar="OUT.html", default="view.html", help="HTML file to write (default view.html)")
    p.add_argument("--scene", metavar="SCENE", help="scene JSON with the obstacles (for a plan JSON input)")
    p.add_argument("--robot", metavar="URDF", help="robot URDF (default: the bundled Saika-3)")
    p.add_argument("--gif", metavar="OUT.gif", help="also write the animated top view with CoM and ZMP")
    p.add_argument("--json", metavar="OUT.json", help="also write the footplan.timed/1 contact sequence")


def cli_view(args) -> int:
    """``footplan view``: 0 on success; errors propagate to the CLI's one-line handler."""
    from . import Robot, Scene, plan

    robot = Robot.from_urdf(args.robot) if args.robot else None
    with open(args.input, encoding="utf-8") as f:
        text = f.read()
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as e:
        raise ValueError(f"{args.input}: not JSON: {e}") from None
    if isinstance(doc, dict) and "footsteps" in doc:
        the_plan = plan_from_json(text)
        scene = Scene.load(args.scene) if args.scene else None
    else:
        scene = Scene.from_json(text)
        the_plan = plan(scene, robot=robot)
    if not the_plan.found:
        raise ValueError("the plan reaches no goal (found: false): nothing to walk")
    walk = timed(the_plan, scene, robot)
    view(walk, scene, args.output, title=os.path.basename(args.input))
    print(f"view: {args.output}")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            f.write(walk.to_json())
        print(f"contacts: {args.json}")
    if args.gif:
        walk_gif(walk, scene, args.gif)
        print(f"gif: {args.gif}")
    c = walk.checks
    print(f"duration: {walk.duration:.2f} s, zmp excursions: {c['zmp_excursions']}, "
          f"sole intersections: {c['sole_intersections']}, min zmp margin: {c['min_zmp_margin']:.4f} m")
    return 0


class _CallableModule(types.ModuleType):
    """``footplan.view(...)`` calls :func:`view` while ``footplan.view.timed`` etc. stay reachable:
    the module itself is callable, so a package-level ``from . import view`` needs no function
    of the same name shadowing it."""

    def __call__(self, *args, **kwargs):
        return view(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule


_PAGE = r"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>__TITLE__</title>
<style>
html,body{margin:0;height:100%;background:#f4f4f0;font:13px sans-serif;color:#222;overflow:hidden}
#c{display:block;width:100vw;height:100vh}
#ui{position:fixed;left:8px;bottom:8px;right:8px;display:flex;gap:8px;align-items:center;
background:rgba(255,255,255,.85);padding:6px 10px;border-radius:6px}
#ui input[type=range]{flex:1}
#info{position:fixed;left:8px;top:8px;background:rgba(255,255,255,.85);padding:6px 10px;border-radius:6px}
</style></head><body>
<canvas id="c"></canvas>
<div id="info">__TITLE__ &middot; drag to orbit, wheel to zoom, space to play/pause</div>
<div id="ui"><button id="play">pause</button><input id="time" type="range" min="0" max="1000" value="0">
<span id="clock">0.00 s</span><label><input id="follow" type="checkbox" checked> follow</label></div>
<script>
"use strict";
window.footplanErrors = [];
window.addEventListener("error", function (e) {
  window.footplanErrors.push(String(e.message));
  document.body.dataset.errors = window.footplanErrors.join(" | ");
});
const D = __DATA__;
const canvas = document.getElementById("c"), ctx = canvas.getContext("2d");
const slider = document.getElementById("time"), clock = document.getElementById("clock");
const playBtn = document.getElementById("play"), follow = document.getElementById("follow");
const hash = new URLSearchParams(location.hash.slice(1));
let t = hash.has("t") ? Math.min(D.duration, Math.max(0, parseFloat(hash.get("t")) || 0)) : 0;
let playing = !hash.has("t") && !hash.has("paused");
let az = -0.9, el = 0.55, dist = 2.2, last = null;
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const norm = (a) => { const n = Math.hypot(a[0], a[1], a[2]) || 1; return [a[0] / n, a[1] / n, a[2] / n]; };
function frameIndex() { return Math.min(D.frames.length - 1, Math.max(0, Math.round(t / D.dt))); }
function robotCentre() {
  const f = D.frames[frameIndex()][0];
  return [f[3], f[7], f[11]];
}
function sceneCentre() {
  let lo = [1e9, 1e9], hi = [-1e9, -1e9];
  for (const c of D.com) { lo = [Math.min(lo[0], c[0]), Math.min(lo[1], c[1])]; hi = [Math.max(hi[0], c[0]), Math.max(hi[1], c[1])]; }
  return [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, 0.2, Math.max(hi[0] - lo[0], hi[1] - lo[1])];
}
const SC = sceneCentre();
let cam;
function setCamera(W, H) {
  const target = follow.checked ? robotCentre() : [SC[0], SC[1], SC[2]];
  const d = follow.checked ? dist : Math.max(dist, SC[3] * 1.2);
  const eye = [target[0] + d * Math.cos(el) * Math.cos(az), target[1] + d * Math.cos(el) * Math.sin(az), target[2] + d * Math.sin(el)];
  const fwd = norm(sub(target, eye)), right = norm(cross(fwd, [0, 0, 1])), up = cross(right, fwd);
  cam = { eye, fwd, right, up, f: 0.9 * Math.min(W, H), W, H };
}
function project(p) {
  const v = sub(p, cam.eye), z = dot(v, cam.fwd);
  if (z < 0.05) return null;
  return [cam.W / 2 + cam.f * dot(v, cam.right) / z, cam.H / 2 - cam.f * dot(v, cam.up) / z, z];
}
const LIGHT = norm([0.4, -0.3, 0.85]);
function shade(rgb, n) {
  const k = 0.55 + 0.45 * Math.abs(dot(n, LIGHT));
  return "rgb(" + rgb.map((c) => Math.round(c * k)).join(",") + ")";
}
let faces = [];
function face(pts, rgb, alpha) {
  const n = norm(cross(sub(pts[1], pts[0]), sub(pts[2], pts[0])));
  const q = pts.map(project);
  if (q.some((x) => x === null)) return;
  const depth = q.reduce((s, x) => s + x[2], 0) / q.length;
  faces.push({ q, depth, fill: shade(rgb, n), alpha: alpha || 1 });
}
function prism(base, z0, z1, rgb, alpha) {
  const n = base.length;
  for (let i = 0; i < n; i++) {
    const a = base[i], b = base[(i + 1) % n];
    face([[a[0], a[1], z0], [b[0], b[1], z0], [b[0], b[1], z1], [a[0], a[1], z1]], rgb, alpha);
  }
  face(base.map((p) => [p[0], p[1], z1]), rgb, alpha);
}
function apply(m, p) {
  return [m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3], m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7],
          m[8] * p[0] + m[9] * p[1] + m[10] * p[2] + m[11]];
}
function mul(a, b) {  // 3x4 times 3x4 (affine)
  const r = [];
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 4; j++) {
      r.push(a[4 * i] * b[j] + a[4 * i + 1] * b[4 + j] + a[4 * i + 2] * b[8 + j] + (j === 3 ? a[4 * i + 3] : 0));
    }
  }
  return r;
}
function box(m, size, rgb) {
  const h = size.map((s) => s / 2), c = [];
  for (let k = 0; k < 8; k++) c.push(apply(m, [k & 1 ? h[0] : -h[0], k & 2 ? h[1] : -h[1], k & 4 ? h[2] : -h[2]]));
  for (const f of [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]) face(f.map((i) => c[i]), rgb);
}
function soleCorners(x, y, th, z) {
  const L = D.foot.length / 2, W = D.foot.width / 2, c = Math.cos(th), s = Math.sin(th);
  return [[L, -W], [L, W], [-L, W], [-L, -W]].map(([a, b]) => [x + c * a - s * b, y + s * a + c * b, z]);
}
function polyline(pts, colour, width) {
  ctx.strokeStyle = colour; ctx.lineWidth = width; ctx.beginPath();
  let pen = false;
  for (const p of pts) {
    const q = project(p);
    if (!q) { pen = false; continue; }
    if (pen) ctx.lineTo(q[0], q[1]); else ctx.moveTo(q[0], q[1]);
    pen = true;
  }
  ctx.stroke();
}
const OBST = { 1: [158, 202, 225], 2: [120, 120, 120], 3: [201, 162, 126] };
function draw() {
  const W = canvas.clientWidth, H = canvas.clientHeight;
  if (canvas.width !== W || canvas.height !== H) { canvas.width = W; canvas.height = H; }
  setCamera(W, H);
  ctx.fillStyle = "#f4f4f0"; ctx.fillRect(0, 0, W, H);
  // Floor grid, every 0.5 m around the walk.
  ctx.globalAlpha = 0.5;
  const g0x = Math.floor((SC[0] - SC[3]) * 2) / 2, g0y = Math.floor((SC[1] - SC[3]) * 2) / 2, n = Math.ceil(SC[3] * 4) + 2;
  for (let i = 0; i <= n; i++) {
    polyline([[g0x + i / 2, g0y, 0], [g0x + i / 2, g0y + n / 2, 0]], "#c8c8c0", 1);
    polyline([[g0x, g0y + i / 2, 0], [g0x + n / 2, g0y + i / 2, 0]], "#c8c8c0", 1);
  }
  ctx.globalAlpha = 1;
  // Footprints: placed (solid) once touched down, planned (outline) before.
  for (const c of D.contacts) {
    const q = soleCorners(c.x, c.y, c.theta, 0.001).map(project);
    if (q.some((x) => x === null)) continue;
    ctx.beginPath(); q.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1]))); ctx.closePath();
    const colour = c.foot === "left" ? "#1f5fbf" : "#c0392b";
    if (c.t_on <= t) { ctx.fillStyle = colour; ctx.globalAlpha = 0.35; ctx.fill(); ctx.globalAlpha = 1; }
    ctx.strokeStyle = colour; ctx.lineWidth = 1; ctx.stroke();
  }
  for (const s of D.swings) polyline(s.points, s.type === "step_over" ? "#ff7f0e" : "#999999", 1.2);
  polyline(D.com.map((c) => [c[0], c[1], 0.002]), "#2ca02c", 1.5);
  polyline(D.zmp.map((z) => [z[0], z[1], 0.002]), "#d62728", 1);
  faces = [];
  for (const o of D.obstacles) prism(o.corners, 0, o.height, OBST[o.type] || [136, 136, 136], 0.9);
  const fr = D.frames[frameIndex()];
  D.boxes.forEach((boxes, l) => {
    const name = D.links[l], rgb = name.startsWith("l_") ? [90, 130, 210] : name.startsWith("r_") ? [210, 100, 90] : [200, 200, 200];
    for (const [m, size] of boxes) box(mul(fr[l], [].concat(m[0], m[1], m[2])), size, rgb);
  });
  faces.sort((a, b) => b.depth - a.depth);
  for (const f of faces) {
    ctx.beginPath(); f.q.forEach((p, i) => (i ? ctx.lineTo(p[0], p[1]) : ctx.moveTo(p[0], p[1]))); ctx.closePath();
    ctx.globalAlpha = f.alpha; ctx.fillStyle = f.fill; ctx.fill();
    ctx.globalAlpha = 1; ctx.strokeStyle = "rgba(0,0,0,0.25)"; ctx.lineWidth = 0.5; ctx.stroke();
  }
  const rc = project(robotCentre());
  if (rc) document.body.dataset.robot = Math.round(rc[0]) + "," + Math.round(rc[1]);
  document.body.dataset.time = t.toFixed(2);
  clock.textContent = t.toFixed(2) + " s / " + D.duration.toFixed(2) + " s";
  slider.value = String(Math.round(1000 * t / D.duration));
}
function tick(now) {
  if (last !== null && playing) { t += (now - last) / 1000; if (t > D.duration) t = 0; }
  last = now;
  draw();
  requestAnimationFrame(tick);
}
slider.addEventListener("input", () => { t = D.duration * slider.value / 1000; draw(); });
playBtn.addEventListener("click", () => { playing = !playing; playBtn.textContent = playing ? "pause" : "play"; });
follow.addEventListener("change", draw);
window.addEventListener("keydown", (e) => { if (e.code === "Space") { playBtn.click(); e.preventDefault(); } });
let drag = null;
canvas.addEventListener("mousedown", (e) => { drag = [e.clientX, e.clientY]; });
window.addEventListener("mouseup", () => { drag = null; });
window.addEventListener("mousemove", (e) => {
  if (!drag) return;
  az -= (e.clientX - drag[0]) * 0.01; el = Math.min(1.5, Math.max(0.05, el + (e.clientY - drag[1]) * 0.01));
  drag = [e.clientX, e.clientY]; draw();
});
canvas.addEventListener("wheel", (e) => { dist = Math.min(30, Math.max(0.3, dist * Math.exp(e.deltaY * 0.001))); draw(); e.preventDefault(); }, { passive: false });
playBtn.textContent = playing ? "pause" : "play";
draw();
document.body.dataset.ready = "1";
requestAnimationFrame(tick);
</script></body></html>
"""
