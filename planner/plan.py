"""Planning a walk: start snapping, goals (points, standing spots in front of
seats), A* + smoothing + corner rounding, and the timed trajectory.

Grid-level functions (`plan_path`, `plan_to_point`, `plan_to_seat`,
`standing_spot`, `path_through`, `varied_path`) take an `OccupancyGrid` and plain
values; `ScenePlanner` builds the grid from a scene (dict or
`services.schemas.Scene`) once and plans legs on it.

Seeded variety (issue 23): given a `numpy.random.Generator`, `ScenePlanner.plan`
draws, per walk, a standing spot round a seat's facing (up to APPROACH_MAX_DEG
to either side, STAND_DISTANCE_SPREAD nearer or farther) and a via point beside
the shortest path (`varied_path`): the walk bows out through it, still collision
free and at most DEFAULT_MAX_DETOUR longer than the shortest path. A replan
passes the chosen `via` back (`PlanResult.via`) to keep the same line.
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from planner.astar import (DEFAULT_CLEARANCE_WEIGHT, DEFAULT_SMOOTH_TOLERANCE, astar, line_of_sight,
                           polyline_free, round_corners, smooth_path)
from planner.errors import PlanningError
from planner.grid import (DEFAULT_BAND, DEFAULT_CELL, DEFAULT_MARGIN, DEFAULT_RADIUS, GridTooLarge,
                          OccupancyGrid, auto_bounds, build_grid)
from planner.scene import get, object_pose, object_seat, scene_obstacles
from planner.trajectory import DEFAULT_ACCEL, DEFAULT_DT, DEFAULT_SPEED, Trajectory, timed_trajectory
from services.errors import InputError
from simulation.furniture import Seat

DEFAULT_SNAP_RADIUS = 0.5  # how far a blocked start may be moved to the nearest free cell
DEFAULT_STAND_DISTANCE = 0.55  # standing spot: this far in front of the seat's front edge
DEFAULT_STAND_SEARCH = 0.8
DEFAULT_ROUND_RADIUS = 0.35
# Seeded variety (see the module docstring).
DEFAULT_MAX_DETOUR = 0.12  # a varied walk is at most this much longer than the shortest (the issue allows 15 %)
VARIED_MIN_LENGTH = 1.0  # m: a shorter walk keeps its shortest path (no room to bow out)
VIA_SPAN = (0.3, 0.7)  # the via point sits beside this share of the way along the shortest path ...
VIA_OFFSET_MAX = 0.6  # ... up to this far to either side (m) ...
VIA_OFFSET_SHARE = 0.25  # ... and at most this share of the walk's length
VIA_TRIES = 3  # a via point that is blocked or too long a way round is tried again at half the offset
VIA_ROUND_RADIUS = 2.0  # the turn at the via point is rounded this wide: a bow, not a kink
# A via point keeps the planner's full comfort clearance (wall penalty 0: the body radius
# plus DEFAULT_COMFORT from every obstacle), so a bow crosses open floor: one drawn onto the
# inflated edge of a bookshelf (examples/reading_room, brisk, seed 14) had the arms hit it
# at 1.4 m/s and the character fell.
VIA_MAX_PENALTY = 0.0
# The sit policy was trained from starts at any bearing 1-5 m away and from 0.25-0.7 m
# ahead of the front edge (training.tasks.sit): spots within this of the ideal stay inside that.
APPROACH_MAX_DEG = 20.0
STAND_DISTANCE_SPREAD = 0.1


def _xy(p: Sequence[float]) -> tuple[float, float]:
    return (float(p[0]), float(p[1]))


def _fmt(p: Sequence[float]) -> str:
    return f"({p[0]:.2f}, {p[1]:.2f})"


@dataclass
class PlannedPath:
    waypoints: np.ndarray  # (N, 2) world, waypoints[0] = start, waypoints[-1] = goal
    start: tuple[float, float]  # where the walk starts (snapped if needed)
    requested_start: tuple[float, float]
    goal: tuple[float, float]
    start_snapped: bool
    expanded: int
    raw_cells: int
    plan_ms: float

    @property
    def length(self) -> float:
        return float(np.linalg.norm(np.diff(self.waypoints, axis=0), axis=1).sum()) if len(self.waypoints) > 1 else 0.0


def snap_start(grid: OccupancyGrid, start: Sequence[float], snap_radius: float = DEFAULT_SNAP_RADIUS
               ) -> tuple[tuple[float, float], bool]:
    """The start itself if free, else the nearest free cell centre within
    `snap_radius` (e.g. after getting up from a seat, inside its inflated
    footprint); PlanningError("blocked_start") if none."""
    s = _xy(start)
    if not grid.contains(s):
        raise PlanningError("blocked_start", f"start {_fmt(s)} is outside the planning area {_bounds_str(grid)}")
    if grid.is_free(s):
        return s, False
    snapped = grid.nearest_free(s, snap_radius) if snap_radius > 0 else None
    if snapped is None:
        raise PlanningError("blocked_start", f"start {_fmt(s)} is inside an obstacle (within the body radius "
                                             f"{grid.radius:g} m of it) and no free spot is within {snap_radius:g} m")
    return snapped, True


def _bounds_str(grid: OccupancyGrid) -> str:
    b = grid.bounds
    return f"[{b[0]:.2f}, {b[2]:.2f}] x [{b[1]:.2f}, {b[3]:.2f}]"


def plan_path(grid: OccupancyGrid, start: Sequence[float], goal: Sequence[float], *,
              snap_radius: float = DEFAULT_SNAP_RADIUS, goal_snap_radius: float = 0.0,
              clearance_weight: float = DEFAULT_CLEARANCE_WEIGHT, smooth: bool = True,
              round_radius: float = DEFAULT_ROUND_RADIUS,
              smooth_tolerance: float = DEFAULT_SMOOTH_TOLERANCE) -> PlannedPath:
    """A collision-free polyline from start to goal (world xy)."""
    t0 = time.perf_counter()
    req = _xy(start)
    s, snapped = snap_start(grid, req, snap_radius)
    g = _xy(goal)
    if not grid.contains(g):
        raise PlanningError("blocked_goal", f"goal {_fmt(g)} is outside the planning area {_bounds_str(grid)}")
    if not grid.is_free(g):
        alt = grid.nearest_free(g, goal_snap_radius) if goal_snap_radius > 0 else None
        if alt is None:
            raise PlanningError("blocked_goal", f"goal {_fmt(g)} is inside an obstacle (within the body radius "
                                                f"{grid.radius:g} m of it)")
        g = alt
    if grid.region_of(s) != grid.region_of(g):
        raise PlanningError("no_path", f"no collision-free path from {_fmt(s)} to {_fmt(g)}: they lie in "
                                       f"separate free areas (gaps narrower than {2 * grid.radius:g} m are closed)")
    cells, expanded, _ = astar(grid, grid.cell_of(s), grid.cell_of(g), clearance_weight=clearance_weight)
    if len(cells) == 0:  # pragma: no cover - the region check above catches this
        raise PlanningError("no_path", f"no collision-free path from {_fmt(s)} to {_fmt(g)}")
    if smooth:
        pts = smooth_path(grid, cells, s, g, tolerance=smooth_tolerance)
        if round_radius > 0:
            pts = round_corners(grid, pts, round_radius)
    else:
        pts = grid.centers(cells)
        pts[0], pts[-1] = s, g
    return PlannedPath(waypoints=pts, start=s, requested_start=req, goal=g, start_snapped=snapped,
                       expanded=expanded, raw_cells=len(cells), plan_ms=(time.perf_counter() - t0) * 1e3)


def plan_to_point(grid: OccupancyGrid, start: Sequence[float], goal: Sequence[float], **kw: Any) -> PlannedPath:
    return plan_path(grid, start, goal, **kw)


def standing_spot(seat_xy: Sequence[float], facing_yaw_deg: float, front_offset: float = 0.0, *,
                  grid: OccupancyGrid | None = None, distance: float = DEFAULT_STAND_DISTANCE,
                  search_radius: float = DEFAULT_STAND_SEARCH, region: int | None = None,
                  approach_grid: OccupancyGrid | None = None, max_angle_deg: float = 70.0,
                  approach_deg: float = 0.0) -> tuple[float, float]:
    """Where to stand before sitting: `distance` in front of the seat's front edge
    (seat centre + facing * (front_offset + distance)), turned `approach_deg` about
    the seat centre (a seeded walk's approach side).

    With a grid the spot must be free (and in connected `region`, when given);
    with `approach_grid` (the same scene without the seat's own object) it must
    also see the seat centre with a body-wide free corridor, so the character can
    turn and sit. A spot that fails is replaced by the best free cell within
    `search_radius` on the facing side (in front of the front edge, within
    `max_angle_deg` of the facing direction, nearest the ideal spot);
    PlanningError("blocked_goal") when there is none."""
    a = math.radians(facing_yaw_deg)
    f = np.array([math.cos(a), math.sin(a)])
    c = np.asarray(seat_xy[:2], dtype=float)
    b = a + math.radians(approach_deg)
    ideal = c + np.array([math.cos(b), math.sin(b)]) * (front_offset + distance)
    spot = (float(ideal[0]), float(ideal[1]))
    if grid is None:
        return spot

    def ok(p) -> bool:
        if not grid.is_free(p) or (region is not None and grid.region_of(p) != region):
            return False
        return approach_grid is None or line_of_sight(approach_grid, p, c)

    if ok(spot):
        return spot
    i0, j0 = grid.cell_of(spot)
    k = int(math.ceil(search_radius / grid.cell)) + 1
    nx, ny = grid.shape
    ia, ib, ja, jb = max(0, i0 - k), min(nx, i0 + k + 1), max(0, j0 - k), min(ny, j0 + k + 1)
    if ia < ib and ja < jb:
        free = ~grid.blocked[ia:ib, ja:jb]
        if region is not None:
            free &= grid.labels()[ia:ib, ja:jb] == region
        ii, jj = np.nonzero(free)
        if len(ii):
            pts = grid.centers(np.stack([ii + ia, jj + ja], axis=1))
            rel = pts - c
            ahead = rel @ f
            ang = np.degrees(np.arccos(np.clip(ahead / np.maximum(np.linalg.norm(rel, axis=1), 1e-9), -1, 1)))
            d = np.linalg.norm(pts - ideal, axis=1)
            good = (ahead >= front_offset + 0.15) & (ang <= max_angle_deg) & (d <= search_radius)
            score = np.where(good, d + 0.2 * np.radians(ang), np.inf)
            for n in np.argsort(score):
                if not np.isfinite(score[n]):
                    break
                p = (float(pts[n, 0]), float(pts[n, 1]))
                if approach_grid is None or line_of_sight(approach_grid, p, c):
                    return p
    raise PlanningError("blocked_goal", f"no free standing spot in front of the seat at {_fmt(c)} "
                                        f"(facing {facing_yaw_deg:.0f} deg): within {search_radius:g} m of "
                                        f"{_fmt(ideal)} every spot is blocked, unreachable or has no clear "
                                        f"way to the seat")


def plan_to_seat(grid: OccupancyGrid, start: Sequence[float], seat: Seat, *,
                 distance: float = DEFAULT_STAND_DISTANCE, search_radius: float = DEFAULT_STAND_SEARCH,
                 approach_grid: OccupancyGrid | None = None, approach_deg: float = 0.0, **kw: Any) -> PlannedPath:
    """A path to the standing spot in front of a (world-space) seat; see
    `standing_spot` for `approach_grid` and `approach_deg`."""
    s, _ = snap_start(grid, start, kw.get("snap_radius", DEFAULT_SNAP_RADIUS))
    goal = standing_spot(seat.center, seat.facing_yaw_deg, seat.front_offset, grid=grid, distance=distance,
                         search_radius=search_radius, region=grid.region_of(s), approach_grid=approach_grid,
                         approach_deg=approach_deg)
    return plan_path(grid, start, goal, **kw)


def path_through(grid: OccupancyGrid, shortest: PlannedPath, via: Sequence[float], *,
                 max_detour: float = DEFAULT_MAX_DETOUR, **kw: Any) -> PlannedPath | None:
    """The walk of `shortest` (a `plan_path` result) bowed out through the point
    `via`: a search from its start to `via` and one on to its goal, the turn at
    `via` rounded VIA_ROUND_RADIUS wide; None when `via` is blocked, nearer an
    obstacle than VIA_MAX_PENALTY allows or in another free area, or the way through
    it is more than `max_detour` longer or not free."""
    v = _xy(via)
    s, g = shortest.start, shortest.goal
    if not (grid.contains(v) and grid.is_free(v)) or grid.region_of(v) != grid.region_of(s):
        return None
    if grid.penalty[grid.cell_of(v)] > VIA_MAX_PENALTY:
        return None
    try:
        first = plan_path(grid, s, v, **kw)
        second = plan_path(grid, v, g, **kw)
    except PlanningError:
        return None
    pts = np.concatenate([first.waypoints[:-1], second.waypoints])
    k = len(first.waypoints) - 1  # the via point's index
    if 0 < k < len(pts) - 1:
        bow = round_corners(grid, pts[k - 1:k + 2], VIA_ROUND_RADIUS)
        pts = np.concatenate([pts[:k - 1], bow, pts[k + 2:]])
    path = PlannedPath(waypoints=pts, start=s, requested_start=shortest.requested_start, goal=g,
                       start_snapped=shortest.start_snapped, expanded=first.expanded + second.expanded,
                       raw_cells=first.raw_cells + second.raw_cells, plan_ms=first.plan_ms + second.plan_ms)
    if path.length > (1.0 + max_detour) * shortest.length + 1e-9 or not polyline_free(grid, pts):
        return None
    return path


def varied_path(grid: OccupancyGrid, shortest: PlannedPath, rng: np.random.Generator, *,
                max_detour: float = DEFAULT_MAX_DETOUR, **kw: Any) -> tuple[PlannedPath, tuple[float, float] | None]:
    """A seeded near-shortest alternative to `shortest` and its via point: through a
    point beside it (VIA_SPAN of the way along, offset sideways up to VIA_OFFSET_MAX
    or VIA_OFFSET_SHARE of the length), see `path_through`; a blocked or too long
    way round is tried at half the offset, VIA_TRIES times. `shortest` itself (via
    None) when none qualifies or the walk is shorter than VARIED_MIN_LENGTH. Every
    call draws the same two numbers, so the walks after it draw the same whatever
    happens here."""
    along, side = rng.uniform(*VIA_SPAN), rng.uniform(-1.0, 1.0)
    length = shortest.length
    if length < VARIED_MIN_LENGTH:
        return shortest, None
    way = shortest.waypoints
    seg = np.linalg.norm(np.diff(way, axis=0), axis=1)
    cum = np.r_[0.0, np.cumsum(seg)]
    i = int(np.clip(np.searchsorted(cum, along * length, side="right") - 1, 0, len(seg) - 1))
    t = (way[i + 1] - way[i]) / max(seg[i], 1e-12)
    point = way[i] + t * (along * length - cum[i])
    normal = np.array([-t[1], t[0]])
    offset = side * min(VIA_OFFSET_MAX, VIA_OFFSET_SHARE * length)
    for _ in range(VIA_TRIES):
        via = point + offset * normal
        path = path_through(grid, shortest, via, max_detour=max_detour, **kw)
        if path is not None:
            return path, _xy(via)
        offset *= 0.5
    return shortest, None


# ---------------------------------------------------------------------------
# Scene level
# ---------------------------------------------------------------------------


@dataclass
class PlanOptions:
    speed: float = DEFAULT_SPEED
    accel: float = DEFAULT_ACCEL
    dt: float = DEFAULT_DT
    cell_size: float = DEFAULT_CELL
    radius: float = DEFAULT_RADIUS
    z_min: float = DEFAULT_BAND[0]
    z_max: float = DEFAULT_BAND[1]
    margin: float = DEFAULT_MARGIN
    snap_radius: float = DEFAULT_SNAP_RADIUS
    clearance_weight: float = DEFAULT_CLEARANCE_WEIGHT
    round_corners: bool = True
    stand_distance: float = DEFAULT_STAND_DISTANCE

    @classmethod
    def from_any(cls, o: Any) -> "PlanOptions":
        if o is None:
            return cls()
        if isinstance(o, cls):
            return o
        if hasattr(o, "model_dump"):
            o = o.model_dump()
        o = {k: v for k, v in dict(o).items() if v is not None}
        unknown = sorted(set(o) - set(cls.__dataclass_fields__))
        if unknown:
            raise ValueError(f"unknown planner option(s): {', '.join(unknown)}")
        return cls(**o)


@dataclass
class PlanResult:
    """A planned walk. `waypoints` is the polyline the trajectory follows: from
    `requested_start` (where the character is) through `start` (the snapped start,
    when the character stood within the body radius of an obstacle; the same point
    otherwise) to `goal`; every segment after the first step-out is collision free."""

    start: tuple[float, float]
    requested_start: tuple[float, float]
    start_snapped: bool
    goal: tuple[float, float]
    goal_object: str | None
    goal_kind: str  # "point" | "seat" | "object" | "path"
    face_yaw_deg: float | None  # for a seat: the yaw that looks at it from the goal
    waypoints: np.ndarray
    trajectory: Trajectory
    timing_ms: dict = field(default_factory=dict)
    via: tuple[float, float] | None = None  # the point a varied walk bows out through (None: shortest)

    @property
    def length(self) -> float:
        return self.trajectory.length

    def to_dict(self) -> dict:
        r = lambda p: [round(float(p[0]), 4), round(float(p[1]), 4)]  # noqa: E731
        return {"start": r(self.start), "requested_start": r(self.requested_start),
                "start_snapped": self.start_snapped, "goal": r(self.goal), "goal_object": self.goal_object,
                "goal_kind": self.goal_kind,
                "face_yaw_deg": None if self.face_yaw_deg is None else round(self.face_yaw_deg, 3),
                "waypoints": [r(p) for p in self.waypoints], "length": round(self.length, 4),
                "trajectory": self.trajectory.to_dict(),
                "timing_ms": {k: round(v, 3) for k, v in self.timing_ms.items()},
                "via": None if self.via is None else r(self.via)}

    @classmethod
    def from_dict(cls, d: dict) -> "PlanResult":
        return cls(start=_xy(d["start"]), requested_start=_xy(d["requested_start"]),
                   start_snapped=bool(d["start_snapped"]), goal=_xy(d["goal"]), goal_object=d.get("goal_object"),
                   goal_kind=d.get("goal_kind", "point"), face_yaw_deg=d.get("face_yaw_deg"),
                   waypoints=np.asarray(d["waypoints"], float).reshape(-1, 2),
                   trajectory=Trajectory.from_dict(d["trajectory"]), timing_ms=dict(d.get("timing_ms", {})),
                   via=None if d.get("via") is None else _xy(d["via"]))


def _objects(scene: Any) -> list:
    return list(get(scene, "objects", []) or [])


class ScenePlanner:
    """Plans walks in one scene; the occupancy grid is built once (and rebuilt
    larger if a start/goal falls outside automatically chosen bounds)."""

    def __init__(self, scene: Any, options: Any = None, *, loc: Sequence = ("scene",)):
        self.scene = scene
        self.options = PlanOptions.from_any(options)
        self.loc = list(loc)
        o = self.options
        t0 = time.perf_counter()
        self.obstacles = scene_obstacles(_objects(scene), (o.z_min, o.z_max), self.loc + ["objects"])
        self.footprint_ms = (time.perf_counter() - t0) * 1e3
        self._grid: OccupancyGrid | None = None
        self._grid_points: list[tuple[float, float]] = []
        self.grid_ms = 0.0
        self._index = {str(get(obj, "id")): (i, obj) for i, obj in enumerate(_objects(scene))}
        self._without: dict[int, tuple] = {}

    # -- grid ---------------------------------------------------------------
    def _user_bounds(self) -> tuple[float, float, float, float] | None:
        b = get(self.scene, "bounds")
        if b is None:
            return None
        lo, hi = get(b, "min"), get(b, "max")
        return (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))

    def _character_start(self) -> tuple[float, float] | None:
        ch = get(self.scene, "character")
        p = get(ch, "position")
        return _xy(p) if p is not None else None

    def grid(self, points: Sequence[Sequence[float]] = ()) -> OccupancyGrid:
        """The grid, covering `points` too when the bounds are automatic."""
        user = self._user_bounds()
        pts = [_xy(p) for p in points]
        if self._grid is not None and (user is not None or all(self._grid.contains(p) for p in pts)):
            return self._grid
        o = self.options
        if user is not None:
            bounds = user
        else:
            base = [p for p in [self._character_start()] if p is not None]
            self._grid_points = list(dict.fromkeys(self._grid_points + base + pts))
            bounds = auto_bounds([ob.polygon for ob in self.obstacles], self._grid_points, o.margin)
        t0 = time.perf_counter()
        try:
            self._grid = build_grid([ob.polygon for ob in self.obstacles], bounds, cell=o.cell_size,
                                    radius=o.radius)
        except GridTooLarge as exc:
            hint = "" if user is not None else " (set smaller scene bounds, or a larger cell_size)"
            raise InputError(self.loc + ["bounds"], f"{exc}{hint}") from None
        self.grid_ms = (time.perf_counter() - t0) * 1e3
        return self._grid

    def grid_without(self, index: int) -> OccupancyGrid:
        """The same grid without object `index` (to check the way onto its seat)."""
        grid = self.grid()
        key = (index, id(grid))
        cached = self._without.get(index)
        if cached is not None and cached[0] == key:
            return cached[1]
        polys = [ob.polygon for ob in self.obstacles if ob.index != index]
        b = grid.bounds
        g = build_grid(polys, b, cell=grid.cell, radius=grid.radius, comfort=grid.comfort)
        self._without[index] = (key, g)
        return g

    # -- goals --------------------------------------------------------------
    def object(self, object_id: str, loc: Sequence = ("goal", "object")) -> tuple[int, Any]:
        if object_id not in self._index:
            known = ", ".join(repr(k) for k in list(self._index)[:10]) or "none"
            raise InputError(list(loc), f"unknown object id {object_id!r} (scene objects: {known})")
        return self._index[object_id]

    def seat(self, object_id: str, place: int | None = None, place_loc: Sequence | None = None) -> Seat:
        """The object's whole seat, or its seat number `place` (planner.scene.object_seats)."""
        i, obj = self.object(object_id)
        return object_seat(obj, self.loc + ["objects", i], place, place_loc)

    def plan(self, goal: Any, start: Sequence[float] | None = None, *, goal_loc: Sequence = ("goal",),
             rng: np.random.Generator | None = None, via: Sequence[float] | None = None) -> PlanResult:
        """goal: [x, y], {"point": [x, y]}, an object id, {"object": id} (with "seat":
        n, that seat of a multi-seat object), or {"path": [[x, y], ...]} (see
        `plan_through`). An object with a seat is approached at its standing spot; other objects at the nearest reachable
        free point to them. With `rng` the standing spot and the path are drawn
        (see the module docstring); with `via` the walk bows out through that point
        when `path_through` allows it; else the shortest path."""
        if hasattr(goal, "model_dump"):
            goal = goal.model_dump(exclude_none=True)
        if isinstance(goal, dict) and goal.get("path") is not None:
            if len([k for k in ("point", "position", "object") if goal.get(k) is not None]):
                raise InputError(list(goal_loc), 'needs exactly one of "point", "object" or "path"')
            return self.plan_through(goal["path"], start, loc=list(goal_loc) + ["path"])
        o = self.options
        t0 = time.perf_counter()
        if start is None:
            start = self._character_start()
            if start is None:
                raise InputError(self.loc + ["character", "position"], "field required")
        start = _xy(start)
        point, object_id = _parse_goal(goal, list(goal_loc))
        place = goal.get("seat") if isinstance(goal, dict) else None
        kw = dict(snap_radius=o.snap_radius, clearance_weight=o.clearance_weight,
                  round_radius=DEFAULT_ROUND_RADIUS if o.round_corners else 0.0)
        face = None
        if object_id is None:
            grid = self.grid([start, point])
            path = plan_path(grid, start, point, **kw)
            kind = "point"
        else:
            i, obj = self.object(object_id, list(goal_loc) + ["object"])
            seat = None
            if get(obj, "kind") in ("chair", "stool", "sofa", "mesh"):
                try:
                    seat = self.seat(object_id, place, list(goal_loc) + ["seat"])
                except InputError:
                    if get(obj, "kind") != "mesh" or get(obj, "seat") is not None or place is not None:
                        raise
                    seat = None  # no seat surface found on a mesh: approach it like a box
            if seat is not None:
                approach, distance = 0.0, o.stand_distance
                if rng is not None:
                    approach = rng.uniform(-APPROACH_MAX_DEG, APPROACH_MAX_DEG)
                    distance += rng.uniform(-STAND_DISTANCE_SPREAD, STAND_DISTANCE_SPREAD)
                probe = standing_spot(seat.center, seat.facing_yaw_deg, seat.front_offset, distance=distance,
                                      approach_deg=approach)
                grid = self.grid([start, probe])
                path = plan_to_seat(grid, start, seat, distance=distance, approach_grid=self.grid_without(i),
                                    approach_deg=approach, **kw)
                dx, dy = seat.center[0] - path.goal[0], seat.center[1] - path.goal[1]
                face = math.degrees(math.atan2(dy, dx))
                kind = "seat"
            else:
                polys = [ob.polygon for ob in self.obstacles if ob.index == i]
                grid = self.grid([start] + [tuple(p) for poly in polys for p in poly])
                path = self._approach(grid, start, obj, polys, kw)
                kind = "object"
        chosen = None
        if via is not None:
            through = path_through(grid, path, via, **kw)
            path, chosen = (path, None) if through is None else (through, _xy(via))
        elif rng is not None:
            path, chosen = varied_path(grid, path, rng, **kw)
        t1 = time.perf_counter()
        way = _from_requested_start(path.waypoints, path.requested_start, path.start_snapped)
        traj = timed_trajectory(way, o.speed, o.accel, o.dt)
        t2 = time.perf_counter()
        return PlanResult(start=path.start, requested_start=path.requested_start, start_snapped=path.start_snapped,
                          goal=path.goal, goal_object=object_id, goal_kind=kind, face_yaw_deg=face,
                          waypoints=way, trajectory=traj,
                          timing_ms={"footprints": self.footprint_ms, "grid": self.grid_ms,
                                     "search": path.plan_ms, "plan_total": (t1 - t0) * 1e3,
                                     "trajectory": (t2 - t1) * 1e3}, via=chosen)

    def plan_through(self, points: Sequence[Sequence[float]], start: Sequence[float] | None = None,
                     *, loc: Sequence = ("path",)) -> PlanResult:
        """Walk through user waypoints in order (a "follow" action): straight where a
        leg is collision free, re-planned with A* where it is not; one trajectory
        from rest to rest. PlanningError("blocked_goal") names a blocked point."""
        o = self.options
        t0 = time.perf_counter()
        if start is None:
            start = self._character_start()
            if start is None:
                raise InputError(self.loc + ["character", "position"], "field required")
        pts = []
        for k, p in enumerate(points):
            try:
                q = _xy(p)
                if not all(math.isfinite(v) for v in q):
                    raise ValueError
            except (TypeError, ValueError, IndexError):
                raise InputError(list(loc) + [k], "must be [x, y] (finite numbers)") from None
            pts.append(q)
        if not pts:
            raise InputError(list(loc), "needs at least one point")
        grid = self.grid([_xy(start)] + pts)
        kw = dict(snap_radius=o.snap_radius, clearance_weight=o.clearance_weight, round_radius=0.0)
        s, snapped = snap_start(grid, start, o.snap_radius)
        for k, q in enumerate(pts):
            if not grid.is_free(q):
                raise PlanningError("blocked_goal", f"path point {k} {_fmt(q)} is inside an obstacle (within the "
                                                    f"body radius {grid.radius:g} m of it) or outside the area")
        way = [np.asarray([s])]
        cur = s
        search_ms = 0.0
        for q in pts:
            if line_of_sight(grid, cur, q):
                way.append(np.asarray([q]))
            else:
                leg = plan_path(grid, cur, q, **kw)
                search_ms += leg.plan_ms
                way.append(leg.waypoints[1:])
            cur = q
        w = np.concatenate(way)
        keep = np.r_[True, np.linalg.norm(np.diff(w, axis=0), axis=1) > 1e-9]
        w = w[keep]
        if o.round_corners:
            w = round_corners(grid, w, DEFAULT_ROUND_RADIUS)
        t1 = time.perf_counter()
        w = _from_requested_start(w, _xy(start), snapped)
        traj = timed_trajectory(w, o.speed, o.accel, o.dt)
        t2 = time.perf_counter()
        return PlanResult(start=s, requested_start=_xy(start), start_snapped=snapped, goal=pts[-1],
                          goal_object=None, goal_kind="path", face_yaw_deg=None, waypoints=w, trajectory=traj,
                          timing_ms={"footprints": self.footprint_ms, "grid": self.grid_ms, "search": search_ms,
                                     "plan_total": (t1 - t0) * 1e3, "trajectory": (t2 - t1) * 1e3})

    def _approach(self, grid: OccupancyGrid, start, obj, polys, kw) -> PlannedPath:
        """Walk to the reachable free cell closest to the object's footprint."""
        from planner.grid import polygon_distance

        s, _ = snap_start(grid, start, kw["snap_radius"])
        if not polys:  # nothing of it in the height band (a rug): its position
            pos, _ = object_pose(obj)
            polys = [np.array([pos[:2]])]
        ii, jj = np.nonzero(grid.labels() == grid.region_of(s))
        pts = grid.centers(np.stack([ii, jj], axis=1))
        d = np.min([polygon_distance(pts, p) for p in polys], axis=0)
        near = d <= d.min() + grid.cell / 2  # as close to the object as it gets ...
        travel = np.where(near, np.linalg.norm(pts - np.asarray(s), axis=1), np.inf)
        n = int(np.argmin(travel))  # ... and of those, the one nearest the start
        return plan_path(grid, start, (float(pts[n, 0]), float(pts[n, 1])), **kw)


def _from_requested_start(waypoints: np.ndarray, requested: tuple[float, float], snapped: bool) -> np.ndarray:
    """A snapped start (the character stood inside an inflated footprint) is
    walked from where the character really is: the trajectory begins there and
    steps out to the snapped start first."""
    if not snapped:
        return waypoints
    return np.vstack([np.asarray([requested], dtype=float), waypoints])


def _parse_goal(goal: Any, loc: list) -> tuple[tuple[float, float] | None, str | None]:
    if isinstance(goal, str):
        return None, goal
    if hasattr(goal, "model_dump"):
        goal = goal.model_dump()
    if isinstance(goal, dict):
        point, obj = goal.get("point", goal.get("position")), goal.get("object")
        if (point is None) == (obj is None):
            raise InputError(loc, 'needs exactly one of "point" or "object"')
        if obj is not None:
            return None, str(obj)
        goal = point
        loc = loc + ["point"]
    try:
        p = _xy(goal)
        if len(goal) != 2 or not all(math.isfinite(v) for v in p):
            raise ValueError
    except (TypeError, ValueError, IndexError):
        raise InputError(loc, "must be [x, y] (finite numbers)") from None
    return p, None


def plan(scene: Any, goal: Any, start: Sequence[float] | None = None, options: Any = None) -> PlanResult:
    """One walk in a scene (builds the grid; use ScenePlanner to plan several legs)."""
    return ScenePlanner(scene, options).plan(goal, start)


__all__ = ["PlannedPath", "PlanOptions", "PlanResult", "ScenePlanner", "snap_start", "plan_path",
           "plan_to_point", "plan_to_seat", "standing_spot", "path_through", "varied_path", "plan"]
