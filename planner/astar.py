"""A* on the occupancy grid, line-of-sight smoothing and corner rounding.

- `astar(grid, start_cell, goal_cell)`: 8-connected A* with the octile heuristic;
  diagonal steps may not cut a blocked corner; each step costs its length times
  (1 + clearance_weight * penalty), where the grid's penalty rises near blocked
  cells, so paths keep off walls where there is room and still pass narrow doors.
- `smooth_path(grid, cells, start, goal)`: string pulling. From each anchor the
  path jumps to the farthest following cell that is in line of sight, where the
  straight segment may not pass closer to the walls than the A* path itself did
  over that stretch (penalty at most the path's running maximum).
- `round_corners(grid, points, radius)`: replaces corners by quadratic Bezier arcs
  where the arc stays free.

The search, line-of-sight and string-pulling loops are compiled with numba when
it is installed (about 2-5 ms for a 400 x 400 grid); without numba the same
functions run as plain Python (correct, but 100x slower).
"""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from planner.grid import OccupancyGrid

from planner._jit import HAVE_NUMBA
from planner._jit import jit as _jit

DEFAULT_CLEARANCE_WEIGHT = 1.5
# Penalty a smoothed segment may always reach: 0.25 is half the comfort margin
# beyond the inflated boundary (penalty = (1 - d / comfort)^2).
DEFAULT_SMOOTH_TOLERANCE = 0.25
SQRT2 = math.sqrt(2.0)


# ---------------------------------------------------------------------------
# Kernels (numba-compatible subset of Python)
# ---------------------------------------------------------------------------


@_jit
def _heap_push(keys, vals, size, k, v):
    if size >= keys.shape[0]:
        nk = np.empty(keys.shape[0] * 2, np.float64)
        nv = np.empty(keys.shape[0] * 2, np.int64)
        nk[:size] = keys[:size]
        nv[:size] = vals[:size]
        keys, vals = nk, nv
    i = size
    keys[i] = k
    vals[i] = v
    while i > 0:
        p = (i - 1) >> 1
        if keys[p] <= keys[i]:
            break
        keys[p], keys[i] = keys[i], keys[p]
        vals[p], vals[i] = vals[i], vals[p]
        i = p
    return keys, vals, size + 1


@_jit
def _heap_pop(keys, vals, size):
    k0 = keys[0]
    v0 = vals[0]
    size -= 1
    if size > 0:
        keys[0] = keys[size]
        vals[0] = vals[size]
        i = 0
        while True:
            left = 2 * i + 1
            if left >= size:
                break
            c = left
            if left + 1 < size and keys[left + 1] < keys[left]:
                c = left + 1
            if keys[i] <= keys[c]:
                break
            keys[c], keys[i] = keys[i], keys[c]
            vals[c], vals[i] = vals[i], vals[c]
            i = c
    return k0, v0, size


@_jit
def _astar_kernel(blocked, penalty, weight, si, sj, gi, gj, tie):
    """A* over a grid given as flat arrays of shape (nx + 2) * (ny + 2): the grid
    padded with one ring of blocked cells, so neighbours need no bounds checks.
    si, sj, gi, gj are unpadded cell indices."""
    n = blocked.shape[0]
    nyp = int(penalty[n])  # the padded row length rides in penalty's extra slot
    g = np.full(n, np.inf)
    parent = np.full(n, -1, np.int32)
    closed = np.zeros(n, np.uint8)
    keys = np.empty(4096, np.float64)
    vals = np.empty(4096, np.int64)
    size = 0
    s = (si + 1) * nyp + (sj + 1)
    goal = (gi + 1) * nyp + (gj + 1)
    gx = gi + 1
    gy = gj + 1
    g[s] = 0.0
    keys, vals, size = _heap_push(keys, vals, size, 0.0, s)
    offs = (nyp, -nyp, 1, -1, nyp + 1, nyp - 1, -nyp + 1, -nyp - 1)
    side_a = (0, 0, 0, 0, nyp, nyp, -nyp, -nyp)
    side_b = (0, 0, 0, 0, 1, -1, 1, -1)
    sq2 = math.sqrt(2.0)
    expanded = 0
    found = False
    while size > 0:
        _, u, size = _heap_pop(keys, vals, size)
        if closed[u]:
            continue
        if u == goal:
            found = True
            break
        closed[u] = 1
        expanded += 1
        pu = penalty[u]
        gu = g[u]
        for k in range(8):
            v = u + offs[k]
            if blocked[v] or closed[v]:
                continue
            if k >= 4:
                if blocked[u + side_a[k]] or blocked[u + side_b[k]]:
                    continue
                length = sq2
            else:
                length = 1.0
            ng = gu + length * (1.0 + weight * 0.5 * (pu + penalty[v]))
            if ng < g[v]:
                g[v] = ng
                parent[v] = u
                vx = v // nyp
                ax = abs(vx - gx)
                ay = abs(v - vx * nyp - gy)
                h = (max(ax, ay) + (sq2 - 1.0) * min(ax, ay)) * tie
                keys, vals, size = _heap_push(keys, vals, size, ng + h, v)
    if not found:
        return np.zeros((0, 2), np.int64), expanded, np.inf
    count = 1
    v = goal
    while v != s:
        v = parent[v]
        count += 1
    path = np.empty((count, 2), np.int64)
    v = goal
    for k in range(count - 1, -1, -1):
        path[k, 0] = v // nyp - 1
        path[k, 1] = v - (v // nyp) * nyp - 1
        if k > 0:
            v = parent[v]
    return path, expanded, g[goal]


@_jit
def _cell_ok(blocked, penalty, i, j, max_pen):
    nx, ny = blocked.shape
    if i < 0 or j < 0 or i >= nx or j >= ny:
        return False
    if blocked[i, j]:
        return False
    if penalty[i, j] > max_pen:
        return False
    return True


@_jit
def _los_kernel(blocked, penalty, x0, y0, x1, y1, max_pen):
    """Supercover traversal (Amanatides-Woo) of the segment (x0, y0)-(x1, y1) in
    cell units; True when every cell it touches is free and within max_pen."""
    i = int(math.floor(x0))
    j = int(math.floor(y0))
    ie = int(math.floor(x1))
    je = int(math.floor(y1))
    if not _cell_ok(blocked, penalty, i, j, max_pen):
        return False
    dx = x1 - x0
    dy = y1 - y0
    si = 1 if dx > 0 else -1
    sj = 1 if dy > 0 else -1
    if dx != 0.0:
        tdx = abs(1.0 / dx)
        tmx = ((i + 1 - x0) if dx > 0 else (x0 - i)) * tdx
    else:
        tdx = np.inf
        tmx = np.inf
    if dy != 0.0:
        tdy = abs(1.0 / dy)
        tmy = ((j + 1 - y0) if dy > 0 else (y0 - j)) * tdy
    else:
        tdy = np.inf
        tmy = np.inf
    steps = abs(ie - i) + abs(je - j)
    while steps > 0:
        if abs(tmx - tmy) < 1e-12:
            # through a grid vertex: as for a diagonal A* step, neither side
            # cell may be blocked (their wall penalty does not matter)
            if not _cell_ok(blocked, penalty, i + si, j, 2.0):
                return False
            if not _cell_ok(blocked, penalty, i, j + sj, 2.0):
                return False
            i += si
            j += sj
            tmx += tdx
            tmy += tdy
            steps -= 2
        elif tmx < tmy:
            i += si
            tmx += tdx
            steps -= 1
        else:
            j += sj
            tmy += tdy
            steps -= 1
        if not _cell_ok(blocked, penalty, i, j, max_pen):
            return False
    return True


@_jit
def _smooth_kernel(blocked, penalty, pts, pen, tol):
    """Indices of the vertices kept by string pulling over pts (K, 2) in cell units:
    a shortcut may touch cells of penalty up to max(tol, the path's running max)."""
    k = pts.shape[0]
    keep = np.empty(k, np.int64)
    m = 0
    keep[m] = 0
    m += 1
    anchor = 0
    while anchor < k - 1:
        best = anchor + 1
        runmax = max(tol, max(pen[anchor], pen[anchor + 1]))
        j = anchor + 2
        while j < k:
            if pen[j] > runmax:
                runmax = pen[j]
            if _los_kernel(blocked, penalty, pts[anchor, 0], pts[anchor, 1], pts[j, 0], pts[j, 1],
                           runmax + 1e-6):
                best = j
                j += 1
            else:
                break
        keep[m] = best
        m += 1
        anchor = best
    return keep[:m]


# ---------------------------------------------------------------------------
# Python API
# ---------------------------------------------------------------------------


def _arrays(grid: OccupancyGrid) -> tuple[np.ndarray, np.ndarray]:
    return grid.blocked.view(np.uint8), grid.penalty


def _padded(grid: OccupancyGrid) -> tuple[np.ndarray, np.ndarray]:
    """Flat blocked/penalty arrays padded by a ring of blocked cells (cached on the
    grid); the penalty array carries the padded row length in one extra slot."""
    cached = getattr(grid, "_astar_padded", None)
    if cached is not None and cached[0] is grid.blocked and cached[1] is grid.penalty:
        return cached[2], cached[3]
    b = np.pad(grid.blocked, 1, constant_values=True).astype(np.uint8)
    p = np.pad(grid.penalty.astype(np.float64), 1, constant_values=1.0)
    flat_p = np.empty(p.size + 1)
    flat_p[:-1] = p.ravel()
    flat_p[-1] = p.shape[1]
    flat_b = np.ascontiguousarray(b.ravel())
    grid._astar_padded = (grid.blocked, grid.penalty, flat_b, flat_p)  # type: ignore[attr-defined]
    return flat_b, flat_p


def astar(grid: OccupancyGrid, start_cell: Sequence[int], goal_cell: Sequence[int], *,
          clearance_weight: float = DEFAULT_CLEARANCE_WEIGHT, tie: float = 1.0 + 1e-3
          ) -> tuple[np.ndarray, int, float]:
    """(cells (K, 2) from start to goal inclusive, nodes expanded, cost in cell
    units). An empty path means the goal is unreachable. Both cells must be free.
    `tie` > 1 scales the heuristic: it breaks ties towards the goal (1.001) or, larger,
    trades optimality for speed (the cost is at most `tie` times the optimum)."""
    si, sj = int(start_cell[0]), int(start_cell[1])
    gi, gj = int(goal_cell[0]), int(goal_cell[1])
    for (i, j), what in (((si, sj), "start"), ((gi, gj), "goal")):
        if not grid.in_grid(i, j) or grid.blocked[i, j]:
            raise ValueError(f"{what} cell {(i, j)} is blocked or outside the grid")
    blocked, penalty = _padded(grid)
    path, expanded, cost = _astar_kernel(blocked, penalty, float(clearance_weight), si, sj, gi, gj, float(tie))
    return path, int(expanded), float(cost)


def line_of_sight(grid: OccupancyGrid, a: Sequence[float], b: Sequence[float], max_penalty: float = 1.0) -> bool:
    """True when the straight segment a-b (world xy) crosses only free cells (whose
    penalty is at most `max_penalty`)."""
    blocked, penalty = _arrays(grid)
    ox, oy = grid.origin
    c = grid.cell
    return bool(_los_kernel(blocked, penalty, (a[0] - ox) / c, (a[1] - oy) / c, (b[0] - ox) / c,
                            (b[1] - oy) / c, float(max_penalty)))


@_jit
def _polyline_kernel(blocked, penalty, pts, max_pen):
    """True when every segment of the polyline `pts` (K, 2), in cell units, passes
    _los_kernel (checked in order, stopping at the first that does not)."""
    for k in range(pts.shape[0] - 1):
        if not _los_kernel(blocked, penalty, pts[k, 0], pts[k, 1], pts[k + 1, 0], pts[k + 1, 1], max_pen):
            return False
    return True


def polyline_free(grid: OccupancyGrid, points: np.ndarray, max_penalty: float = 1.0) -> bool:
    """True when every segment of the polyline has a line of sight (line_of_sight),
    in one kernel call (the scheduler checks the path ahead of a follow with it)."""
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    cells = np.empty_like(pts)
    cells[:, 0] = (pts[:, 0] - grid.origin[0]) / grid.cell
    cells[:, 1] = (pts[:, 1] - grid.origin[1]) / grid.cell
    blocked, penalty = _arrays(grid)
    return bool(_polyline_kernel(blocked, penalty, cells, float(max_penalty)))


def smooth_path(grid: OccupancyGrid, cells: np.ndarray, start: Sequence[float] | None = None,
                goal: Sequence[float] | None = None, *, tolerance: float = DEFAULT_SMOOTH_TOLERANCE
                ) -> np.ndarray:
    """World waypoints (M, 2) from A* cells (K, 2): exact start/goal at the ends and
    only the vertices string pulling needs in between. A shortcut may pass cells of
    wall penalty up to max(`tolerance`, what the A* path had over that stretch)."""
    cells = np.asarray(cells, dtype=np.int64)
    if len(cells) == 0:
        return np.zeros((0, 2))
    pts = cells.astype(float) + 0.5  # cell units
    ox, oy = grid.origin
    if start is not None:
        pts[0] = ((start[0] - ox) / grid.cell, (start[1] - oy) / grid.cell)
    if goal is not None:
        pts[-1] = ((goal[0] - ox) / grid.cell, (goal[1] - oy) / grid.cell)
    if len(pts) == 1:  # start and goal share a cell
        ends = [p for p in (start, goal) if p is not None]
        return np.array(ends, dtype=float) if ends else pts * grid.cell + np.array([ox, oy])
    blocked, penalty = _arrays(grid)
    pen = penalty[cells[:, 0], cells[:, 1]].astype(np.float64)
    tol = float(tolerance)
    keep = _smooth_kernel(blocked, penalty, np.ascontiguousarray(pts), pen, tol)
    out = pts[keep]
    # A second, exhaustive pass over the few remaining vertices.
    if len(out) > 2:
        res = [0]
        a = 0
        while a < len(out) - 1:
            nxt = a + 1
            for b in range(len(out) - 1, a + 1, -1):
                lim = max(tol, float(pen[keep[a]:keep[b] + 1].max()))
                if _los_kernel(blocked, penalty, out[a, 0], out[a, 1], out[b, 0], out[b, 1], lim + 1e-6):
                    nxt = b
                    break
            res.append(nxt)
            a = nxt
        out = out[res]
    return out * grid.cell + np.array([ox, oy])


def round_corners(grid: OccupancyGrid, points: np.ndarray, radius: float = 0.35,
                  spacing: float = 0.05) -> np.ndarray:
    """Replace each interior corner by a quadratic Bezier arc whose tangent length
    is at most radius * tan(turn / 2) and 45% of each adjacent segment; the arc is
    shrunk (down to a sharp corner) until it is collision free."""
    pts = np.asarray(points, dtype=float)
    if len(pts) < 3 or radius <= 0:
        return pts
    out = [pts[0]]
    for k in range(1, len(pts) - 1):
        p0 = out[-1]
        p, n = pts[k], pts[k + 1]
        u = p - pts[k - 1]
        w = n - p
        lu, lw = np.linalg.norm(u), np.linalg.norm(w)
        if lu < 1e-9 or lw < 1e-9:
            continue
        u, w = u / lu, w / lw
        turn = math.acos(max(-1.0, min(1.0, float(u @ w))))
        if turn < math.radians(2.0):
            out.append(p)
            continue
        avail_u = min(lu * 0.45, np.linalg.norm(p - p0))
        d = min(radius * math.tan(turn / 2), avail_u, lw * 0.45)
        arc = None
        for _ in range(4):
            if d < grid.cell:
                break
            a, b = p - d * u, p + d * w
            m = max(3, int(math.ceil(2 * d / spacing)))
            t = np.linspace(0.0, 1.0, m + 1)[:, None]
            cand = (1 - t) ** 2 * a + 2 * (1 - t) * t * p + t ** 2 * b
            if polyline_free(grid, np.vstack([p0, cand, n])):
                arc = cand
                break
            d *= 0.5
        if arc is None:
            out.append(p)
        else:
            out.extend(arc)
    out.append(pts[-1])
    res = np.array(out)
    # drop repeated points
    keep = np.r_[True, np.linalg.norm(np.diff(res, axis=0), axis=1) > 1e-9]
    return res[keep]


def warm_up() -> None:
    """Compile (or load from numba's cache) the kernels, so the first plan is fast."""
    g = OccupancyGrid(origin=(0.0, 0.0), cell=1.0, blocked=np.zeros((4, 4), bool))
    path, _, _ = astar(g, (0, 0), (3, 3))
    smooth_path(g, path, (0.5, 0.5), (3.5, 3.5))
    polyline_free(g, np.array([[0.5, 0.5], [3.5, 3.5]]))


__all__ = ["HAVE_NUMBA", "DEFAULT_CLEARANCE_WEIGHT", "DEFAULT_SMOOTH_TOLERANCE", "astar", "line_of_sight", "polyline_free", "smooth_path",
           "round_corners", "warm_up"]
