"""Regenerates the bundled rooms (deterministic; run from the repository root).

    python3 assets/scenes/generate.py

Rooms are random but seeded: obstacles are rotated rectangles of three height classes
(type 1 below the ankle, type 2 below the arms, type 3 above), kept apart so a robot can
pass between some of them, and clear of the start and goal stances. The Fig. 10 ring is
laid out by hand below.
"""
import json
import math
import random
from pathlib import Path

HERE = Path(__file__).parent


def rect(cx, cy, length, width, rot):
    c, s = math.cos(rot), math.sin(rot)
    pts = []
    for a, b in [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)]:
        pts.append([round(cx + c * a * length - s * b * width, 4), round(cy + s * a * length + c * b * width, 4)])
    return pts


def room(name, seed, n, size, start, goal, mix, sep=0.32, keep=0.55):
    rng = random.Random(seed)
    obstacles, discs = [], []
    kinds = [k for k, m in mix.items() for _ in range(m)]
    rng.shuffle(kinds)
    tries = 0
    while len(obstacles) < n and tries < 100000:
        tries += 1
        kind = kinds[len(obstacles) % len(kinds)]
        if kind == 1:
            # Thin bars (steppable when narrow) and low slabs.
            length, width = rng.uniform(0.3, 0.8), rng.choice([rng.uniform(0.03, 0.07), rng.uniform(0.15, 0.4)])
            height = round(rng.uniform(0.03, 0.09), 3)
        elif kind == 2:
            length, width = rng.uniform(0.2, 0.6), rng.uniform(0.15, 0.5)
            height = round(rng.uniform(0.2, 0.5), 3)
        else:
            length, width = rng.uniform(0.2, 0.5), rng.uniform(0.2, 0.5)
            height = round(rng.uniform(0.8, 1.6), 3)
        cx, cy = rng.uniform(0.4, size[0] - 0.4), rng.uniform(0.3, size[1] - 0.3)
        r = math.hypot(length, width) / 2
        if any(math.hypot(cx - x, cy - y) < r + rr + sep for x, y, rr in discs):
            continue
        if any(math.hypot(cx - p[0], cy - p[1]) < r + keep for p in (start, goal)):
            continue
        discs.append((cx, cy, r))
        obstacles.append({"id": len(obstacles) + 1, "corners": rect(cx, cy, length, width, rng.uniform(0, math.pi)), "height": height})
    scene = {"name": name, "start": {"x": start[0], "y": start[1], "theta": start[2]}, "goal": {"x": goal[0], "y": goal[1]}, "obstacles": obstacles}
    return scene


def ring():
    # Fig. 10: the goal sits in a pen whose front wall is a low thin bar (obstacle 1); the
    # other walls are too tall to step over, so dodging the bar either way loops back to it.
    walls = [
        {"id": 1, "corners": [[1.45, -0.75], [1.5, -0.75], [1.5, 0.75], [1.45, 0.75]], "height": 0.06},
        {"id": 2, "corners": [[1.5, -0.75], [2.7, -0.75], [2.7, -0.6], [1.5, -0.6]], "height": 0.35},
        {"id": 3, "corners": [[2.55, -0.6], [2.7, -0.6], [2.7, 0.6], [2.55, 0.6]], "height": 1.2},
        {"id": 4, "corners": [[1.5, 0.6], [2.7, 0.6], [2.7, 0.75], [1.5, 0.75]], "height": 0.35},
        {"id": 5, "corners": [[0.9, -1.6], [1.2, -1.6], [1.2, -1.0], [0.9, -1.0]], "height": 0.8},
        {"id": 6, "corners": [[0.9, 1.0], [1.2, 1.0], [1.2, 1.6], [0.9, 1.6]], "height": 0.4},
    ]
    return {"name": "Fig. 10 ring: only stepping over the bar reaches the goal", "start": {"x": 0.0, "y": 0.0, "theta": 0.0}, "goal": {"x": 2.05, "y": 0.0}, "obstacles": walls}


def main():
    scenes = {
        "room20.json": room("20-obstacle room of mixed types (Figs. 11-12)", 11, 20, (5.0, 3.6), (0.3, 0.3, 0.0), (4.6, 3.2), {1: 7, 2: 8, 3: 5}),
        "fig13_room.json": room("Room with 14 obstacles (Fig. 13)", 13, 14, (4.5, 3.0), (0.3, 1.5, 0.0), (4.2, 1.4), {1: 5, 2: 6, 3: 3}),
        "fig15_sparse.json": room("Sparse room, little branching (Fig. 15)", 15, 6, (4.5, 3.0), (0.3, 0.4, 0.0), (4.2, 2.6), {1: 2, 2: 3, 3: 1}, sep=0.6),
        "fig10_ring.json": ring(),
    }
    # Fig. 14: a tall (type-3, hatched) obstacle beside low ones: the robot keeps a wider berth.
    fig14 = room("Type-3 obstacle gets a wider berth (Fig. 14)", 14, 8, (4.5, 3.0), (0.3, 1.5, 0.0), (4.2, 1.5), {1: 3, 2: 5}, sep=0.4)
    fig14["obstacles"] = [o for o in fig14["obstacles"] if math.hypot(*(sum(c[i] for c in o["corners"]) / 4 - (2.25, 1.5)[i] for i in (0, 1))) > 0.8]
    fig14["obstacles"].append({"id": 100, "corners": rect(2.25, 1.5, 0.5, 0.6, 0.3), "height": 1.4})
    scenes["fig14_type3.json"] = fig14
    for name, scene in scenes.items():
        (HERE / name).write_text(json.dumps(scene, indent=1) + "\n")


if __name__ == "__main__":
    main()
