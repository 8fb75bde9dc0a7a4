"""Planner benchmark: a cluttered 20 m x 20 m scene at 5 cm cells (400 x 400).

Prints the footprint, grid-build and plan times (medians over repeated runs) for
long walks across the scene. Target: a plan (A* + smoothing + corner rounding +
trajectory) in at most 20 ms.

    .venv/bin/python bench/bench_planner.py [--runs 7] [--seed 0] [--check]

--check exits 1 when the median plan time misses the target.
"""
from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from planner.astar import HAVE_NUMBA, astar, warm_up  # noqa: E402
from planner.plan import ScenePlanner, plan_path  # noqa: E402
from planner.trajectory import timed_trajectory  # noqa: E402

SIZE = 20.0
TARGET_MS = 20.0


def box(id_, x, y, sx, sy, sz, yaw=0.0):
    return {"id": id_, "kind": "box", "pose": {"position": [x, y, 0.0], "yaw_deg": yaw}, "size": [sx, sy, sz]}


def cluttered_scene(seed: int = 0) -> dict:
    """Outer walls, internal walls with doors (a floor plan of rooms) and ~60
    pieces of furniture at random poses."""
    rng = np.random.default_rng(seed)
    t, h = 0.1, 2.5
    objs = [box("wall_s", SIZE / 2, t / 2, SIZE, t, h), box("wall_n", SIZE / 2, SIZE - t / 2, SIZE, t, h),
            box("wall_w", t / 2, SIZE / 2, t, SIZE, h), box("wall_e", SIZE - t / 2, SIZE / 2, t, SIZE, h)]
    # internal walls at x = 7, 13 and y = 7, 13, each with 1 m doors
    k = 0
    for c in (7.0, 13.0):
        for vertical in (True, False):
            doors = sorted(rng.uniform(1.0, SIZE - 1.0, 2))
            edges = [0.0] + [v for d in doors for v in (d - 0.5, d + 0.5)] + [SIZE]
            for a, b in zip(edges[0::2], edges[1::2]):
                if b - a < 0.2:
                    continue
                m, L = (a + b) / 2, b - a
                objs.append(box(f"iw{k}", c, m, t, L, h) if vertical else box(f"iw{k}", m, c, L, t, h))
                k += 1
    kinds = ["chair", "stool", "sofa", "table", "cabinet", "chair", "stool", "table"]
    placed: list[tuple[float, float, float]] = []
    n = tries = 0
    while n < 50 and tries < 20000:
        tries += 1
        kind = kinds[n % len(kinds)]
        x, y = rng.uniform(0.8, SIZE - 0.8, 2)
        r = {"sofa": 1.1, "table": 0.8, "cabinet": 0.7}.get(kind, 0.45)
        if any(math.hypot(x - px, y - py) < r + pr + 0.6 for px, py, pr in placed):
            continue
        if any(abs(v - c) < r + 0.15 for v in (x, y) for c in (7.0, 13.0)):
            continue  # keep the doorways and walls clear
        yaw = float(rng.choice([0.0, 90.0, 180.0, -90.0, rng.uniform(-180, 180)]))
        oid = f"{kind}_{n}"
        if kind in ("chair", "stool", "sofa"):
            objs.append({"id": oid, "kind": kind, "pose": {"position": [x, y, 0.0], "yaw_deg": yaw}})
        elif kind == "table":
            objs.append(box(oid, x, y, 1.2, 0.8, 0.75, yaw))
        else:
            objs.append(box(oid, x, y, 1.0, 0.45, 1.9, yaw))
        placed.append((x, y, r))
        n += 1
    return {"version": 1, "objects": objs, "character": {"position": [1.0, 1.0], "yaw_deg": 0.0},
            "bounds": {"min": [0.0, 0.0], "max": [SIZE, SIZE]}}


def queries(grid, count: int, seed: int, min_dist: float = 14.0):
    """Start/goal pairs in the largest free region, far apart."""
    rng = np.random.default_rng(seed + 1)
    labels = grid.labels()
    sizes = np.bincount(labels.ravel())
    sizes[0] = 0
    main = int(np.argmax(sizes))
    ii, jj = np.nonzero(labels == main)
    cells = np.stack([ii, jj], axis=1)
    out: list = []
    for _ in range(100000):
        if len(out) == count:
            break
        a, b = cells[rng.integers(len(cells), size=2)]
        pa, pb = grid.center_of(*a), grid.center_of(*b)
        if math.dist(pa, pb) >= min_dist:
            out.append((pa, pb))
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--queries", type=int, default=5)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--check", action="store_true", help="exit 1 if the median plan time exceeds the target")
    args = ap.parse_args(argv)

    t0 = time.perf_counter()
    warm_up()
    warm_s = time.perf_counter() - t0
    scene = cluttered_scene(args.seed)

    footprint_ms, grid_ms = [], []
    for _ in range(args.runs):
        t0 = time.perf_counter()
        sp = ScenePlanner(scene)
        t1 = time.perf_counter()
        grid = sp.grid()
        t2 = time.perf_counter()
        footprint_ms.append((t1 - t0) * 1e3)
        grid_ms.append((t2 - t1) * 1e3)
    n_polys = len(sp.obstacles)
    qs = queries(grid, args.queries, args.seed)

    search_ms, plan_ms, expanded, lengths = [], [], [], []
    for start, goal in qs:
        for _ in range(args.runs):
            t0 = time.perf_counter()
            cells, exp, _ = astar(grid, grid.cell_of(start), grid.cell_of(goal))
            t1 = time.perf_counter()
            path = plan_path(grid, start, goal)
            traj = timed_trajectory(path.waypoints)
            t2 = time.perf_counter()
            search_ms.append((t1 - t0) * 1e3)
            plan_ms.append((t2 - t1) * 1e3)
        expanded.append(exp)
        lengths.append(traj.length)

    med = statistics.median
    print(f"planner benchmark: {SIZE:g} m x {SIZE:g} m, {len(scene['objects'])} objects -> {n_polys} obstacle "
          f"polygons, grid {grid.shape[0]} x {grid.shape[1]} at {grid.cell:g} m, "
          f"{100 * grid.blocked.mean():.0f}% blocked; numba={HAVE_NUMBA} (kernel load/compile {warm_s:.2f} s)")
    print(f"  footprints (scene objects -> polygons): median {med(footprint_ms):7.2f} ms")
    print(f"  grid build (rasterise + inflate + EDT): median {med(grid_ms):7.2f} ms")
    print(f"  A* search only:                         median {med(search_ms):7.2f} ms  "
          f"(max {max(search_ms):.2f}; {int(med(expanded))} nodes expanded, median)")
    print(f"  plan (A* + smoothing + rounding + trajectory): median {med(plan_ms):7.2f} ms  "
          f"(max {max(plan_ms):.2f}) over {len(qs)} walks x {args.runs} runs, "
          f"walk length {min(lengths):.1f}-{max(lengths):.1f} m")
    ok = med(plan_ms) <= TARGET_MS
    print(f"  target plan <= {TARGET_MS:g} ms: {'met' if ok else 'MISSED'}")
    return 0 if ok or not args.check else 1


if __name__ == "__main__":
    sys.exit(main())
