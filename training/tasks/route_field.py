"""The walk to a seat round the piece's own parts, as a distance field.

`training.tasks.sit.approach_route` routes a walk round a seat's footprint box: for
a chaise or a corner sofa (an L in plan) the box's front corner is the far end of the
chaise deck or of the other run, and the straight line from there to the seat
crosses the deck: side and behind starts walked into it and fell (session 22). Here
each object gets a field over the floor around it: the length of the shortest walk
from each cell to the seat centre that keeps a body's radius off every part, entering
the seat through a corridor out of its front edge. The route's heading is down the
field's gradient and its length the field's value, read off by bilinear
interpolation per environment step.
"""
from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from planner.grid import DEFAULT_BAND, DEFAULT_RADIUS, build_grid
from simulation import furniture as F

FIELD_CELL = 0.1  # m
FIELD_REACH = 7.0  # m from the seat centre: starts are 1-5 m out, pushed out of the footprint
BLOCKED_COST = 20.0  # a cell inside a part (or within the body's radius of one) costs this per metre
CORRIDOR_OUT = 1.0  # m beyond the seat's front edge the entry corridor reaches
GRADIENT_STEP = 0.05  # m: half the central difference of the field


def part_polygons(furniture, position, yaw_deg: float, band=DEFAULT_BAND) -> list[np.ndarray]:
    """World floor polygons (each (K, 2)) of the parts of a procedural or upholstered
    piece that reach into the height band a walking body occupies."""
    out = []
    for part in furniture.parts:  # simulation.furniture.Part or simulation.upholstered.ConvexPart
        lo, hi = part.z_range
        if hi + position[2] < band[0] or lo + position[2] > band[1]:
            continue
        poly = part.footprint()
        out.append(F.pose_points(np.c_[poly, np.zeros(len(poly))], position, yaw_deg)[:, :2])
    return out


@numba.njit(cache=True)
def _fast_sweep(dist: np.ndarray, cost: np.ndarray, cell: float, fixed: np.ndarray, max_cycles: int) -> None:
    """Solve |grad dist| = cost in place (first-order upwind Godunov scheme, Gauss-Seidel
    sweeps in the four diagonal orders until nothing changes); `fixed` cells keep
    their values."""
    nx, ny = dist.shape
    inf = np.inf
    for _ in range(max_cycles):
        change = 0.0
        for order in range(4):
            for ii in range(nx):
                i = ii if order % 2 == 0 else nx - 1 - ii
                for jj in range(ny):
                    j = jj if order // 2 == 0 else ny - 1 - jj
                    if fixed[i, j]:
                        continue
                    a = min(dist[i - 1, j] if i > 0 else inf, dist[i + 1, j] if i < nx - 1 else inf)
                    b = min(dist[i, j - 1] if j > 0 else inf, dist[i, j + 1] if j < ny - 1 else inf)
                    if a == inf and b == inf:
                        continue
                    step = cost[i, j] * cell
                    if abs(a - b) >= step:
                        new = min(a, b) + step
                    else:
                        new = 0.5 * (a + b + np.sqrt(2.0 * step * step - (a - b) ** 2))
                    if new < dist[i, j]:
                        change = max(change, dist[i, j] - new)
                        dist[i, j] = new
        if change < 1e-7:
            break


def walk_distance(cost: np.ndarray, origin: np.ndarray, cell: float, goal: np.ndarray) -> np.ndarray:
    """Walk length from every cell centre of `cost` (per-metre cost, (nx, ny), first
    cell centre at `origin`) to the point `goal`: the eikonal equation solved by fast
    sweeping, so the field's gradient points along the walk in any direction (a
    graph search on the grid's 8 neighbours has gradients in 8 directions only). The
    four cells round the goal start at their straight distance to it."""
    nx, ny = cost.shape
    dist = np.full((nx, ny), np.inf)
    fixed = np.zeros((nx, ny), dtype=np.bool_)
    g = (np.asarray(goal, dtype=float) - origin) / cell
    i0 = np.clip(np.floor(g).astype(int), 0, [nx - 2, ny - 2])
    for di in (0, 1):
        for dj in (0, 1):
            i, j = i0[0] + di, i0[1] + dj
            dist[i, j] = np.linalg.norm((np.array([i, j]) - g) * cell) * cost[i, j]
            fixed[i, j] = True
    _fast_sweep(dist, np.asarray(cost, dtype=np.float64), float(cell), fixed, 200)
    return dist.astype(np.float32)


def seat_walk_field(polygons: list[np.ndarray], seat: F.Seat, cell: float = FIELD_CELL,
                    reach: float = FIELD_REACH, radius: float = DEFAULT_RADIUS) -> tuple[np.ndarray, np.ndarray]:
    """(origin (2,), field (nx, ny)): the walk length from each cell centre to the
    world seat `seat`'s centre round `polygons` (inflated by `radius`), the last
    stretch through a corridor the seat's width (at most a body's) straight out of
    its front edge."""
    c = np.asarray(seat.center[:2], dtype=float)
    grid = build_grid(polygons, (c[0] - reach, c[1] - reach, c[0] + reach, c[1] + reach), cell=cell,
                      radius=radius)
    nx, ny = grid.shape
    xs = grid.origin[0] + (np.arange(nx) + 0.5) * cell
    ys = grid.origin[1] + (np.arange(ny) + 0.5) * cell
    rel = np.stack(np.meshgrid(xs, ys, indexing="ij"), -1) - c
    facing = np.asarray(seat.facing)
    u = rel @ facing
    v = rel @ np.array([-facing[1], facing[0]])
    half = max(min(0.5 * seat.width, radius), cell)
    corridor = (u >= -cell) & (u <= seat.front_offset + CORRIDOR_OUT) & (np.abs(v) <= half)
    cost = np.where(grid.blocked & ~corridor, BLOCKED_COST, 1.0)
    origin = np.array([xs[0], ys[0]])
    return origin, walk_distance(cost, origin, cell, c)


@dataclass
class RouteFields:
    """One seat-walk field per object, stacked: `origins` (n, 2) world position of
    each field's first cell centre, `fields` (n, nx, ny) walk lengths."""

    origins: np.ndarray
    fields: np.ndarray
    cell: float = FIELD_CELL

    @staticmethod
    def build(objects, radius: float = DEFAULT_RADIUS) -> "RouteFields":
        """Fields for training.tasks.sit.SeatObject-likes (furniture, position, yaw,
        seat), keeping the root `radius` off every part; every field the same size,
        as `reach` and `cell` are shared."""
        origins, fields = [], []
        for o in objects:
            deg = float(np.degrees(o.yaw))
            polys = part_polygons(o.furniture, np.asarray(o.position, dtype=float), deg)
            origin, field = seat_walk_field(polys, o.seat.posed(o.position, deg), radius=radius)
            origins.append(origin)
            fields.append(field)
        return RouteFields(np.stack(origins), np.stack(fields))

    def sample(self, k: np.ndarray, xy: np.ndarray) -> np.ndarray:
        """Bilinear field value of object k[i] at xy[i] (clamped to the field's edge)."""
        _, nx, ny = self.fields.shape
        g = (xy - self.origins[k]) / self.cell
        g = np.clip(g, 0.0, [nx - 1.000001, ny - 1.000001])
        i0 = np.floor(g).astype(np.int64)
        t = g - i0
        f = self.fields
        a = f[k, i0[:, 0], i0[:, 1]]
        b = f[k, i0[:, 0] + 1, i0[:, 1]]
        c = f[k, i0[:, 0], i0[:, 1] + 1]
        d = f[k, i0[:, 0] + 1, i0[:, 1] + 1]
        return ((a * (1 - t[:, 0]) + b * t[:, 0]) * (1 - t[:, 1]) + (c * (1 - t[:, 0]) + d * t[:, 0]) * t[:, 1])

    def route(self, k: np.ndarray, root_xy: np.ndarray, centre: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """As approach_route: (n, 2) a point the walk heads for (1 m down the field's
        gradient; the seat centre where the gradient vanishes) and (n,) the walk
        length left."""
        h = GRADIENT_STEP
        dx = self.sample(k, root_xy + [h, 0.0]) - self.sample(k, root_xy - [h, 0.0])
        dy = self.sample(k, root_xy + [0.0, h]) - self.sample(k, root_xy - [0.0, h])
        grad = np.stack([dx, dy], 1) / (2 * h)
        norm = np.linalg.norm(grad, axis=1)
        down = -grad / np.maximum(norm, 1e-9)[:, None]
        flat = norm < 0.2
        heading = np.where(flat[:, None], centre, root_xy + down)
        return heading, self.sample(k, root_xy)
