"""2D occupancy grid for walking: obstacles in the character's height band,
inflated by its body radius.

`OccupancyGrid.blocked[i, j]` is True where the character's centre may not be:
cell (i, j) has its centre at origin + ((i + 0.5) * cell, (j + 0.5) * cell), i along
x, j along y. A cell is blocked when its centre lies within `radius` of an obstacle
polygon (exact point-to-polygon distance, so thin legs and walls are never missed)
or outside the planning bounds. `clearance` is the distance from each cell centre
to the nearest blocked cell centre and `penalty` (0..1) rises towards blocked
cells, for a cost that keeps paths off the walls.

Scene objects become obstacle polygons in `planner.scene`; this module only
takes world-space convex polygons.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Iterable, Sequence

import numpy as np
from scipy import ndimage

from planner._jit import HAVE_NUMBA, jit

DEFAULT_CELL = 0.05
DEFAULT_RADIUS = 0.25
DEFAULT_BAND = (0.05, 1.8)
DEFAULT_MARGIN = 1.0
DEFAULT_COMFORT = 0.30  # metres beyond the inflated boundary where the wall penalty fades out
MAX_CELLS = 4_000_000  # 100 m x 100 m at 5 cm


class GridTooLarge(ValueError):
    """The planning area would need more than MAX_CELLS cells."""


@dataclass
class OccupancyGrid:
    origin: tuple[float, float]
    cell: float
    blocked: np.ndarray  # (nx, ny) bool
    radius: float = DEFAULT_RADIUS
    comfort: float = DEFAULT_COMFORT
    clearance: np.ndarray = field(default=None, repr=False)  # (nx, ny) float32, metres
    penalty: np.ndarray = field(default=None, repr=False)  # (nx, ny) float32 in [0, 1]
    _labels: np.ndarray | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        self.blocked = np.ascontiguousarray(self.blocked, dtype=bool)
        if self.clearance is None or self.penalty is None:
            self._update_fields()

    def _update_fields(self) -> None:
        free = ~self.blocked
        if free.all():
            clear = np.full(self.blocked.shape, np.inf, np.float32)
        else:
            clear = (ndimage.distance_transform_edt(free) * self.cell).astype(np.float32)
        self.clearance = clear
        beyond = np.maximum(clear - self.cell, 0.0)
        pen = np.clip(1.0 - beyond / max(self.comfort, 1e-9), 0.0, 1.0) ** 2
        pen[self.blocked] = 1.0
        self.penalty = np.ascontiguousarray(pen, dtype=np.float32)
        self._labels = None

    # -- geometry -----------------------------------------------------------
    @property
    def shape(self) -> tuple[int, int]:
        return self.blocked.shape  # type: ignore[return-value]

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        nx, ny = self.shape
        return (self.origin[0], self.origin[1], self.origin[0] + nx * self.cell, self.origin[1] + ny * self.cell)

    def cell_of(self, xy: Sequence[float]) -> tuple[int, int]:
        return (int(math.floor((xy[0] - self.origin[0]) / self.cell)),
                int(math.floor((xy[1] - self.origin[1]) / self.cell)))

    def center_of(self, i: int, j: int) -> tuple[float, float]:
        return (self.origin[0] + (i + 0.5) * self.cell, self.origin[1] + (j + 0.5) * self.cell)

    def centers(self, cells: np.ndarray) -> np.ndarray:
        """World xy (N, 2) of cells (N, 2)."""
        c = np.asarray(cells, dtype=float)
        return np.asarray(self.origin) + (c + 0.5) * self.cell

    def in_grid(self, i: int, j: int) -> bool:
        return 0 <= i < self.shape[0] and 0 <= j < self.shape[1]

    def contains(self, xy: Sequence[float]) -> bool:
        return self.in_grid(*self.cell_of(xy))

    def contains_all(self, points: np.ndarray) -> bool:
        """contains() of every row of `points` (K, 2), in one pass."""
        pts = np.asarray(points, dtype=float).reshape(-1, 2)
        i = np.floor((pts[:, 0] - self.origin[0]) / self.cell)
        j = np.floor((pts[:, 1] - self.origin[1]) / self.cell)
        return bool(((i >= 0) & (i < self.shape[0]) & (j >= 0) & (j < self.shape[1])).all())

    def is_free(self, xy: Sequence[float]) -> bool:
        i, j = self.cell_of(xy)
        return self.in_grid(i, j) and not self.blocked[i, j]

    # -- connectivity -------------------------------------------------------
    def labels(self) -> np.ndarray:
        """Connected free regions (4-connected, as A* forbids corner cutting); 0 = blocked."""
        if self._labels is None:
            self._labels, _ = ndimage.label(~self.blocked)
        return self._labels

    def region_of(self, xy: Sequence[float]) -> int:
        i, j = self.cell_of(xy)
        return int(self.labels()[i, j]) if self.in_grid(i, j) else 0

    def nearest_free(self, xy: Sequence[float], max_radius: float, region: int | None = None
                     ) -> tuple[float, float] | None:
        """The free cell centre nearest to `xy` within `max_radius` (optionally in one
        connected region), or None."""
        i0, j0 = self.cell_of(xy)
        k = int(math.ceil(max_radius / self.cell)) + 1
        nx, ny = self.shape
        ia, ib = max(0, i0 - k), min(nx, i0 + k + 1)
        ja, jb = max(0, j0 - k), min(ny, j0 + k + 1)
        if ia >= ib or ja >= jb:
            return None
        sub = ~self.blocked[ia:ib, ja:jb]
        if region is not None:
            sub = sub & (self.labels()[ia:ib, ja:jb] == region)
        ii, jj = np.nonzero(sub)
        if len(ii) == 0:
            return None
        pts = self.centers(np.stack([ii + ia, jj + ja], axis=1))
        d = np.linalg.norm(pts - np.asarray(xy[:2], dtype=float), axis=1)
        n = int(np.argmin(d))
        if d[n] > max_radius:
            return None
        return (float(pts[n, 0]), float(pts[n, 1]))


# ---------------------------------------------------------------------------
# Building
# ---------------------------------------------------------------------------


def polygon_distance(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Distance from each point (M, 2) to a convex counter-clockwise polygon (K, 2);
    0 inside. A polygon of one or two vertices is a point or a segment."""
    P = np.asarray(points, dtype=float)
    a = np.asarray(poly, dtype=float)
    b = np.roll(a, -1, axis=0)
    ab = b - a  # (K, 2)
    ap = P[:, None, :] - a[None, :, :]  # (M, K, 2)
    L2 = np.maximum((ab ** 2).sum(axis=1), 1e-18)
    t = np.clip((ap * ab[None]).sum(axis=2) / L2[None], 0.0, 1.0)
    d = np.sqrt(((ap - t[..., None] * ab[None]) ** 2).sum(axis=2)).min(axis=1)
    if len(a) >= 3:
        cross = ab[None, :, 0] * ap[..., 1] - ab[None, :, 1] * ap[..., 0]
        d = np.where((cross >= -1e-12).all(axis=1), 0.0, d)
    return d


@jit
def _raster_kernel(blocked, x0, y0, cell, poly, radius, ia, ib, ja, jb):
    """Mark cells of blocked[ia:ib, ja:jb] whose centre is within `radius` of the
    convex counter-clockwise polygon (inside counts as distance 0)."""
    k = poly.shape[0]
    r2 = radius * radius
    for i in range(ia, ib):
        px = x0 + (i + 0.5) * cell
        for j in range(ja, jb):
            if blocked[i, j]:
                continue
            py = y0 + (j + 0.5) * cell
            inside = k >= 3
            dmin = np.inf
            for e in range(k):
                ax = poly[e, 0]
                ay = poly[e, 1]
                bx = poly[(e + 1) % k, 0]
                by = poly[(e + 1) % k, 1]
                ex = bx - ax
                ey = by - ay
                wx = px - ax
                wy = py - ay
                if ex * wy - ey * wx < -1e-12:
                    inside = False
                l2 = ex * ex + ey * ey
                t = (wx * ex + wy * ey) / l2 if l2 > 1e-18 else 0.0
                if t < 0.0:
                    t = 0.0
                elif t > 1.0:
                    t = 1.0
                dx = wx - t * ex
                dy = wy - t * ey
                d2 = dx * dx + dy * dy
                if d2 < dmin:
                    dmin = d2
            if inside or dmin <= r2:
                blocked[i, j] = True


def _ccw(poly: np.ndarray) -> np.ndarray:
    p = np.asarray(poly, dtype=float)
    if len(p) >= 3:
        area = np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1])
        if area < 0:
            p = p[::-1]
    return p


def polygons_bounds(polygons: Iterable[np.ndarray]) -> tuple[float, float, float, float] | None:
    pts = [np.asarray(p, dtype=float).reshape(-1, 2) for p in polygons]
    pts = [p for p in pts if len(p)]
    if not pts:
        return None
    allp = np.concatenate(pts)
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    return (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))


def auto_bounds(polygons: Iterable[np.ndarray], points: Iterable[Sequence[float]] = (),
                margin: float = DEFAULT_MARGIN) -> tuple[float, float, float, float]:
    """The extent of the obstacles and the given points (start, goals), plus a margin."""
    polys = list(polygons)
    pts = [np.asarray(p[:2], dtype=float).reshape(1, 2) for p in points]
    b = polygons_bounds(polys + pts)
    if b is None:
        b = (0.0, 0.0, 0.0, 0.0)
    return (b[0] - margin, b[1] - margin, b[2] + margin, b[3] + margin)


def build_grid(polygons: Iterable[np.ndarray], bounds: Sequence[float], *, cell: float = DEFAULT_CELL,
               radius: float = DEFAULT_RADIUS, comfort: float = DEFAULT_COMFORT,
               max_cells: int = MAX_CELLS) -> OccupancyGrid:
    """Rasterise convex world polygons (each (K, 2)) inflated by `radius` onto a grid
    covering `bounds` = (xmin, ymin, xmax, ymax)."""
    xmin, ymin, xmax, ymax = (float(v) for v in bounds)
    if not (cell > 0 and xmax > xmin and ymax > ymin):
        raise ValueError("bounds must have xmin < xmax, ymin < ymax and cell > 0")
    nx = max(1, int(math.ceil((xmax - xmin) / cell - 1e-9)))
    ny = max(1, int(math.ceil((ymax - ymin) / cell - 1e-9)))
    if nx * ny > max_cells:
        raise GridTooLarge(f"the planning area {xmax - xmin:.1f} m x {ymax - ymin:.1f} m needs {nx * ny} cells "
                           f"at {cell:g} m; the limit is {max_cells}")
    blocked = np.zeros((nx, ny), dtype=bool)
    reach = radius + 1e-9
    for poly in polygons:
        p = _ccw(np.asarray(poly, dtype=float).reshape(-1, 2))
        if len(p) == 0:
            continue
        lo, hi = p.min(axis=0) - reach, p.max(axis=0) + reach
        ia = max(0, int(math.floor((lo[0] - xmin) / cell - 0.5)))
        ib = min(nx, int(math.ceil((hi[0] - xmin) / cell - 0.5)) + 1)
        ja = max(0, int(math.floor((lo[1] - ymin) / cell - 0.5)))
        jb = min(ny, int(math.ceil((hi[1] - ymin) / cell - 0.5)) + 1)
        if ia >= ib or ja >= jb:
            continue
        if HAVE_NUMBA:
            _raster_kernel(blocked, xmin, ymin, float(cell), np.ascontiguousarray(p), float(radius), ia, ib, ja, jb)
            continue
        xs = xmin + (np.arange(ia, ib) + 0.5) * cell
        ys = ymin + (np.arange(ja, jb) + 0.5) * cell
        X, Y = np.meshgrid(xs, ys, indexing="ij")
        d = polygon_distance(np.stack([X.ravel(), Y.ravel()], axis=1), p).reshape(X.shape)
        blocked[ia:ib, ja:jb] |= d <= radius
    return OccupancyGrid(origin=(xmin, ymin), cell=float(cell), blocked=blocked, radius=float(radius),
                         comfort=float(comfort))


__all__ = [
    "DEFAULT_CELL", "DEFAULT_RADIUS", "DEFAULT_BAND", "DEFAULT_MARGIN", "DEFAULT_COMFORT", "MAX_CELLS",
    "OccupancyGrid", "GridTooLarge", "build_grid", "auto_bounds", "polygons_bounds", "polygon_distance",
]
