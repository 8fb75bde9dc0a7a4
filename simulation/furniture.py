"""Procedural seats (chair, stool, sofa) built from convex primitives.

Shared by the server (scene building, planning) and training (random train/test
furniture). Conventions: metres, z up, floor at z = 0. The object frame has its
origin on the floor under the seat centre and the seat faces +x (a seated person
looks towards +x).

Dimensions (`FurnitureDims`):
- seat_height: floor to the top of the seat surface.
- seat_width: usable seat width along the object's y axis (between the arms).
- seat_depth: seat depth along x (front edge at x = +seat_depth / 2).
- back_height: top of the backrest measured ABOVE THE SEAT TOP; 0 = no back.
- arm_height: top of the armrests measured ABOVE THE SEAT TOP; 0 = no arms.
- round_seat: stools only; a round seat of diameter seat_width (depth = width).

Every part is a box or an upright cylinder (`Part`), so each is convex and maps
straight onto a MuJoCo box/cylinder geom (`Part.mjcf()`). Backs stand behind the
seat (x < -depth/2) and arms outside it (|y| > width/2), so the whole seat surface
is usable.
"""
from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field, replace
from typing import Any, Iterable, Literal, Sequence

import numpy as np
import trimesh

KINDS: tuple[str, ...] = ("chair", "stool", "sofa")

# The sit policy's root target sits 5 cm above the seat-top centre, where a seated
# pelvis rests (the thighs hold it 4.5-8.7 cm up, training.analysis.error_floor). It
# was 10 cm to session 23, which no seated body reaches: 40-60 mm of every sit's error
# was that gap. The shipped sit policy was trained on this value (task.target_offset).
SIT_TARGET_OFFSET = 0.05


# ---------------------------------------------------------------------------
# Dimensions
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class FurnitureDims:
    seat_height: float
    seat_width: float
    seat_depth: float
    back_height: float = 0.0
    arm_height: float = 0.0
    round_seat: bool = False

    def to_dict(self) -> dict:
        return asdict(self)

    def replace(self, **changes: Any) -> "FurnitureDims":
        return replace(self, **changes)


_DEFAULTS: dict[str, FurnitureDims] = {
    "chair": FurnitureDims(seat_height=0.45, seat_width=0.46, seat_depth=0.44, back_height=0.42),
    "stool": FurnitureDims(seat_height=0.46, seat_width=0.38, seat_depth=0.38, round_seat=True),
    "sofa": FurnitureDims(seat_height=0.42, seat_width=1.80, seat_depth=0.60,
                          back_height=0.40, arm_height=0.20),
}

# Realistic ranges the random generator samples from (min, max), per kind.
# `p_back` / `p_arms` / `p_round`: probability that a sampled object has one.
RANGES: dict[str, dict[str, Any]] = {
    "chair": dict(seat_height=(0.40, 0.60), seat_width=(0.42, 0.55), seat_depth=(0.40, 0.52),
                  back_height=(0.30, 0.55), arm_height=(0.18, 0.28), p_back=0.8, p_arms=0.35),
    "stool": dict(seat_height=(0.35, 0.60), seat_width=(0.33, 0.45), seat_depth=(0.33, 0.45),
                  back_height=(0.0, 0.0), arm_height=(0.0, 0.0), p_back=0.0, p_arms=0.0, p_round=0.6),
    "sofa": dict(seat_height=(0.35, 0.48), seat_width=(1.20, 2.20), seat_depth=(0.55, 0.70),
                 back_height=(0.30, 0.50), arm_height=(0.12, 0.25), p_back=0.95, p_arms=0.85),
}

# What the sit policy was trained on (training/tasks/sit.py samples its seats from
# RANGES through furniture_split): seat-top heights above the floor, the deepest
# seat (sofas), and the widest seat made for one person (chairs, stools). User
# meshes are held to these (simulation.meshes).
TRAINED_SEAT_HEIGHTS: tuple[float, float] = (min(r["seat_height"][0] for r in RANGES.values()),
                                             max(r["seat_height"][1] for r in RANGES.values()))
# The seat heights the service accepts on a user's mesh: the trained range, and below
# it the upholstered families' low seats (simulation.upholstered: club armchairs from
# 0.30 m, cushion sofas from 0.32 m), on which the shipped sit and get-up were
# measured through the service (`python -m training.analysis.handover_eval --family F`;
# docs/training-log.md, "Sessions 21-22").
SUPPORTED_SEAT_HEIGHTS: tuple[float, float] = (0.30, TRAINED_SEAT_HEIGHTS[1])
TRAINED_SEAT_DEPTH_MAX: float = max(r["seat_depth"][1] for r in RANGES.values())
TRAINED_SINGLE_SEAT_WIDTH_MAX: float = max(RANGES[k]["seat_width"][1] for k in ("chair", "stool"))

# What build_furniture() accepts at all (beyond this the shape stops being a seat).
LIMITS: dict[str, tuple[float, float]] = dict(
    seat_height=(0.15, 1.20), seat_width=(0.25, 5.0), seat_depth=(0.25, 3.0),
    back_height=(0.0, 2.0), arm_height=(0.0, 1.5),
)

DIM_FIELDS = ("seat_height", "seat_width", "seat_depth", "back_height", "arm_height")


def _check_kind(kind: str) -> str:
    if kind not in _DEFAULTS:
        raise ValueError(f"unknown furniture kind {kind!r}; expected one of {', '.join(KINDS)}")
    return kind


def default_dims(kind: str) -> FurnitureDims:
    """The kind's default dimensions."""
    return _DEFAULTS[_check_kind(kind)]


def dims_problems(dims: FurnitureDims) -> list[tuple[str, str]]:
    """[(field, message)] for values outside `LIMITS`; [] when buildable."""
    out = []
    for name in DIM_FIELDS:
        v = float(getattr(dims, name))
        lo, hi = LIMITS[name]
        if not math.isfinite(v) or v < lo or v > hi:
            out.append((name, f"must be between {lo:g} and {hi:g} m (got {v:g})"))
    return out


def dims_from_spec(kind: str, spec: Any = None, loc: Sequence = ("dims",)) -> FurnitureDims:
    """Merge user overrides (a dict, a pydantic model or None; None values mean
    "default") over the kind's defaults and check them. Raises
    `services.errors.InputError` with loc + [field] on a bad value."""
    base = default_dims(kind)
    if spec is None:
        return base
    if hasattr(spec, "model_dump"):
        spec = spec.model_dump()
    changes = {k: v for k, v in dict(spec).items() if v is not None}
    unknown = set(changes) - set(DIM_FIELDS) - {"round_seat"}
    from services.errors import InputError

    if unknown:
        raise InputError(list(loc) + [sorted(unknown)[0]], "unknown furniture dimension")
    try:
        changes = {k: (bool(v) if k == "round_seat" else float(v)) for k, v in changes.items()}
    except (TypeError, ValueError):
        raise InputError(list(loc), "dimensions must be numbers") from None
    if kind == "stool" and "seat_depth" in changes and "round_seat" not in changes:
        # A stool given a depth different from its width is a square stool.
        if abs(changes["seat_depth"] - changes.get("seat_width", base.seat_width)) > 1e-9:
            changes["round_seat"] = False
    dims = replace(base, **changes)
    if dims.round_seat:
        dims = replace(dims, seat_depth=dims.seat_width)
    problems = dims_problems(dims)
    if problems:
        name, msg = problems[0]
        raise InputError(list(loc) + [name], msg)
    return dims


# ---------------------------------------------------------------------------
# Geometry records
# ---------------------------------------------------------------------------


def _rot2(yaw_deg: float) -> np.ndarray:
    a = math.radians(yaw_deg)
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s], [s, c]])


def yaw_quat(yaw_deg: float) -> tuple[float, float, float, float]:
    """MuJoCo quaternion (w, x, y, z) of a rotation about +z."""
    a = math.radians(yaw_deg) / 2.0
    return (math.cos(a), 0.0, 0.0, math.sin(a))


def pose_points(points: np.ndarray, position: Sequence[float], yaw_deg: float) -> np.ndarray:
    """Object-frame points (N, 2) or (N, 3) into the world (rotate about z, translate)."""
    p = np.asarray(points, dtype=float)
    out = p.copy()
    out[:, :2] = p[:, :2] @ _rot2(yaw_deg).T + np.asarray(position[:2], dtype=float)
    if p.shape[1] == 3 and len(position) > 2:
        out[:, 2] = p[:, 2] + float(position[2])
    return out


@dataclass(frozen=True)
class Part:
    """A convex primitive: an upright box (half extents hx, hy, hz, rotated by yaw
    about z) or an upright cylinder (half_extents = (r, r, half_height))."""

    name: str
    shape: Literal["box", "cylinder"]
    center: tuple[float, float, float]
    half_extents: tuple[float, float, float]
    yaw_deg: float = 0.0

    @property
    def radius(self) -> float:
        return float(self.half_extents[0])

    @property
    def z_range(self) -> tuple[float, float]:
        return (self.center[2] - self.half_extents[2], self.center[2] + self.half_extents[2])

    def footprint(self, segments: int = 16) -> np.ndarray:
        """Counter-clockwise floor polygon (N, 2) of the part (cylinders as a
        circumscribed `segments`-gon, so it covers the circle)."""
        c = np.asarray(self.center[:2], dtype=float)
        if self.shape == "cylinder":
            r = self.radius / math.cos(math.pi / segments)
            t = np.arange(segments) * (2 * math.pi / segments)
            return c + r * np.stack([np.cos(t), np.sin(t)], axis=1)
        hx, hy = self.half_extents[0], self.half_extents[1]
        local = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
        return local @ _rot2(self.yaw_deg).T + c

    def corners(self) -> np.ndarray:
        """The 8 corners (8, 3) of the part's (yaw-aligned) bounding box."""
        hx, hy, hz = self.half_extents
        if self.shape == "cylinder":
            hx = hy = self.radius
        local = np.array([[sx * hx, sy * hy, sz * hz]
                          for sz in (-1, 1) for sy in (-1, 1) for sx in (-1, 1)])
        local[:, :2] = local[:, :2] @ _rot2(self.yaw_deg).T
        return local + np.asarray(self.center, dtype=float)

    def mesh(self, sections: int = 24) -> trimesh.Trimesh:
        tf = np.eye(4)
        tf[:3, :3] = trimesh.transformations.rotation_matrix(math.radians(self.yaw_deg), [0, 0, 1])[:3, :3]
        tf[:3, 3] = self.center
        if self.shape == "cylinder":
            return trimesh.creation.cylinder(radius=self.radius, height=2 * self.half_extents[2],
                                             sections=sections, transform=tf)
        return trimesh.creation.box(extents=[2 * h for h in self.half_extents], transform=tf)

    def posed(self, position: Sequence[float], yaw_deg: float) -> "Part":
        """The same part placed in the world by an object pose."""
        c = pose_points(np.array([self.center], dtype=float), position, yaw_deg)[0]
        return replace(self, center=(float(c[0]), float(c[1]), float(c[2])),
                       yaw_deg=float(self.yaw_deg + yaw_deg))

    def mjcf(self) -> dict:
        """Attributes of the matching MuJoCo geom (in this part's frame)."""
        if self.shape == "cylinder":
            size = (self.radius, self.half_extents[2])
        else:
            size = tuple(self.half_extents)
        return {"type": self.shape, "size": tuple(float(s) for s in size),
                "pos": tuple(float(c) for c in self.center), "quat": yaw_quat(self.yaw_deg)}


def wrap_deg(a: float) -> float:
    """An angle in degrees as (-180, 180]."""
    a = (float(a) + 180.0) % 360.0 - 180.0
    return 180.0 if a == -180.0 else a


@dataclass(frozen=True)
class Seat:
    """Where to sit. `center` is the seat-top centre; the seated person faces
    `facing_yaw_deg`; `depth` runs along the facing direction, `width` across it;
    the seat's front edge is `front_offset` ahead of the centre (in the plane)."""

    center: tuple[float, float, float]
    facing_yaw_deg: float
    height: float
    depth: float
    width: float
    front_offset: float

    @property
    def facing(self) -> tuple[float, float]:
        a = math.radians(self.facing_yaw_deg)
        return (math.cos(a), math.sin(a))

    @property
    def front_center(self) -> tuple[float, float]:
        f = self.facing
        return (self.center[0] + f[0] * self.front_offset, self.center[1] + f[1] * self.front_offset)

    def sit_target(self, offset: float = SIT_TARGET_OFFSET) -> tuple[float, float, float]:
        """The sit policy's root target: `offset` above the seat-top centre."""
        return (self.center[0], self.center[1], self.center[2] + offset)

    def posed(self, position: Sequence[float], yaw_deg: float) -> "Seat":
        """The seat in the world, for an object at `position` turned by `yaw_deg`."""
        pos = list(position) + [0.0] * (3 - len(position))
        c = pose_points(np.array([self.center], dtype=float), pos, yaw_deg)[0]
        return replace(self, center=(float(c[0]), float(c[1]), float(c[2])),
                       facing_yaw_deg=float(self.facing_yaw_deg + yaw_deg),
                       height=float(c[2]))

    def report(self) -> dict:
        """The seat as validation, job metrics and clip headers report it (a world
        seat: `posed`; the floor is z = 0)."""
        return {"position": [round(float(c), 4) for c in self.center], "height_m": round(float(self.height), 4),
                "facing_yaw_deg": round(wrap_deg(self.facing_yaw_deg), 2),
                "width_m": round(float(self.width), 3), "depth_m": round(float(self.depth), 3)}


@dataclass(frozen=True)
class Furniture:
    kind: str
    dims: FurnitureDims
    parts: tuple[Part, ...]
    seat: Seat  # the whole seat (a sofa's middle): what the shipped sit policy was trained on
    visual: trimesh.Trimesh = field(repr=False, compare=False)
    # The places one person sits, numbered from the sitter's left to right: a chair's
    # or stool's one seat; a sofa's cushions (seat_positions).
    seats: tuple[Seat, ...] = ()

    def bounds(self) -> np.ndarray:
        """Axis-aligned bounds (2, 3) of all parts in the object frame."""
        pts = np.concatenate([p.corners() for p in self.parts])
        return np.stack([pts.min(axis=0), pts.max(axis=0)])

    def bounding_box_corners(self) -> np.ndarray:
        """The 8 corners (8, 3) of the object-frame bounding box, ordered
        x fastest, then y, then z (bottom four first)."""
        lo, hi = self.bounds()
        return np.array([[(lo, hi)[ix][0], (lo, hi)[iy][1], (lo, hi)[iz][2]]
                         for iz in (0, 1) for iy in (0, 1) for ix in (0, 1)])

    def footprint(self) -> np.ndarray:
        """Counter-clockwise convex floor polygon (N, 2) covering every part."""
        return convex_hull_2d(np.concatenate([p.footprint() for p in self.parts]))

    def footprint_rect(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """(centre_xy, half_extents_xy) of the object-frame footprint rectangle."""
        lo, hi = self.bounds()
        c = (lo[:2] + hi[:2]) / 2
        h = (hi[:2] - lo[:2]) / 2
        return (float(c[0]), float(c[1])), (float(h[0]), float(h[1]))

    def posed_parts(self, position: Sequence[float], yaw_deg: float) -> list[Part]:
        return [p.posed(position, yaw_deg) for p in self.parts]


def convex_hull_2d(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise convex hull (monotone chain) of 2D points."""
    pts = np.unique(np.round(np.asarray(points, dtype=float)[:, :2], 12), axis=0)
    if len(pts) < 3:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower: list = []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    upper: list = []
    for p in pts[::-1]:
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


# ---------------------------------------------------------------------------
# Builders
# ---------------------------------------------------------------------------


def _box(name: str, lo: Sequence[float], hi: Sequence[float]) -> Part:
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    c, h = (lo + hi) / 2, (hi - lo) / 2
    return Part(name, "box", tuple(float(v) for v in c), tuple(float(v) for v in h))


def _cyl(name: str, x: float, y: float, r: float, z0: float, z1: float) -> Part:
    return Part(name, "cylinder", (float(x), float(y), (z0 + z1) / 2), (float(r), float(r), (z1 - z0) / 2))


def _legs(xs: Iterable[float], ys: Iterable[float], size: float, z1: float, round_: bool = False) -> list[Part]:
    out = []
    for i, x in enumerate(xs):
        for j, y in enumerate(ys):
            name = f"leg_{'fb'[i]}{'lr'[j]}"
            if round_:
                out.append(_cyl(name, x, y, size / 2, 0.0, z1))
            else:
                out.append(_box(name, (x - size / 2, y - size / 2, 0.0), (x + size / 2, y + size / 2, z1)))
    return out


def _chair_parts(d: FurnitureDims, with_back_allowed: bool = True) -> list[Part]:
    sh, w, dp = d.seat_height, d.seat_width, d.seat_depth
    t = min(0.05, 0.3 * sh)
    leg = min(0.045, 0.15 * min(w, dp))
    parts = [_box("seat", (-dp / 2, -w / 2, sh - t), (dp / 2, w / 2, sh))]
    xs = (dp / 2 - leg / 2, -dp / 2 + leg / 2)
    ys = (w / 2 - leg / 2, -w / 2 + leg / 2)
    parts += _legs(xs, ys, leg, sh - t)
    if d.back_height > 0 and with_back_allowed:
        bt = 0.04
        parts.append(_box("back", (-dp / 2 - bt, -w / 2, sh - t), (-dp / 2, w / 2, sh + d.back_height)))
    if d.arm_height > 0:
        aw, at = 0.05, min(0.04, d.arm_height / 2)
        top = sh + d.arm_height
        for side, sgn in (("l", 1.0), ("r", -1.0)):
            y0, y1 = sorted((sgn * w / 2, sgn * (w / 2 + aw)))
            parts.append(_box(f"arm_{side}", (-dp / 2, y0, top - at), (dp / 2, y1, top)))
            for end, x in (("f", dp / 2 - 0.035), ("b", -dp / 2 + 0.035)):
                parts.append(_box(f"arm_post_{side}{end}", (x - 0.025, y0, sh - t), (x + 0.025, y1, top - at)))
    return parts


def _stool_parts(d: FurnitureDims) -> list[Part]:
    if not d.round_seat:
        return _chair_parts(d)
    sh, r = d.seat_height, d.seat_width / 2
    t = min(0.05, 0.3 * sh)
    leg_r = min(0.018, 0.12 * r)
    parts = [_cyl("seat", 0.0, 0.0, r, sh - t, sh)]
    ring = 0.7 * r
    for k in range(4):
        a = math.pi / 4 + k * math.pi / 2
        parts.append(_cyl(f"leg_{k}", ring * math.cos(a), ring * math.sin(a), leg_r, 0.0, sh - t))
    # back/arms on a round stool are unusual but allowed: as on a chair
    if d.back_height > 0 or d.arm_height > 0:
        extra = _chair_parts(replace(d, round_seat=False))
        parts += [p for p in extra if p.name.startswith(("back", "arm"))]
    return parts


def _sofa_parts(d: FurnitureDims) -> list[Part]:
    sh, w, dp = d.seat_height, d.seat_width, d.seat_depth
    lh = min(0.08, 0.2 * sh)  # short legs
    ct = min(0.12, 0.3 * sh)  # cushion thickness
    aw = 0.15 if d.arm_height > 0 else 0.0
    bt = 0.18 if d.back_height > 0 else 0.0
    parts = [
        _box("base", (-dp / 2, -w / 2, lh), (dp / 2, w / 2, sh - ct)),
        _box("cushion", (-dp / 2, -w / 2, sh - ct), (dp / 2, w / 2, sh)),
    ]
    if bt > 0:
        parts.append(_box("back", (-dp / 2 - bt, -w / 2 - aw, lh), (-dp / 2, w / 2 + aw, sh + d.back_height)))
    if aw > 0:
        top = sh + d.arm_height
        parts.append(_box("arm_l", (-dp / 2, w / 2, lh), (dp / 2, w / 2 + aw, top)))
        parts.append(_box("arm_r", (-dp / 2, -w / 2 - aw, lh), (dp / 2, -w / 2, top)))
    leg = 0.05
    x0, x1 = -dp / 2 - bt + leg / 2 + 0.01, dp / 2 - leg / 2 - 0.01
    y = w / 2 + aw - leg / 2 - 0.01
    parts += _legs((x1, x0), (y, -y), leg, lh)
    return parts


def build_furniture(kind: str, dims: FurnitureDims | None = None) -> Furniture:
    """Parts, visual mesh and seat of a chair / stool / sofa (object frame)."""
    _check_kind(kind)
    d = dims if dims is not None else default_dims(kind)
    if d.round_seat:
        d = replace(d, seat_depth=d.seat_width)
    problems = dims_problems(d)
    if problems:
        name, msg = problems[0]
        raise ValueError(f"{kind} {name} {msg}")
    if kind == "chair":
        parts = _chair_parts(d)
    elif kind == "stool":
        parts = _stool_parts(d)
    else:
        parts = _sofa_parts(d)
    seat = Seat(center=(0.0, 0.0, d.seat_height), facing_yaw_deg=0.0, height=d.seat_height,
                depth=d.seat_depth, width=d.seat_width, front_offset=d.seat_depth / 2)
    visual = trimesh.util.concatenate([p.mesh() for p in parts])
    seats = seat_positions(seat) if kind == "sofa" else (seat,)
    return Furniture(kind=kind, dims=d, parts=tuple(parts), seat=seat, visual=visual, seats=seats)


SEAT_PLACE_WIDTH = 0.6  # m of a sofa's seat one sitter takes (a cushion: 0.55-0.65 m)


def seat_positions(seat: Seat, place_width: float = SEAT_PLACE_WIDTH) -> tuple[Seat, ...]:
    """A long seat split into places for one sitter each: round(width / place_width)
    equal places (at least one), numbered from the sitter's left (the seat frame's
    +y when facing +x) to right, each facing the way the seat does."""
    n = max(1, int(round(seat.width / place_width)))
    fx, fy = seat.facing
    left = (-fy, fx)  # the sitter's left
    places = []
    for k in range(n):
        along = seat.width / 2 - (k + 0.5) * seat.width / n
        c = (seat.center[0] + along * left[0], seat.center[1] + along * left[1], seat.center[2])
        places.append(replace(seat, center=c, width=seat.width / n))
    return tuple(places)


def seat_number_error(object_id: str, count: int, place: int) -> str:
    """Why `place` is not one of an object's `count` seats (the message users see)."""
    return (f"object {object_id!r} has {count} seat(s), numbered 0-{count - 1} from the sitter's left; "
            f"there is no seat {place}")


# ---------------------------------------------------------------------------
# Random furniture and the fixed train/test split
# ---------------------------------------------------------------------------


def as_rng(rng: np.random.Generator | int | None) -> np.random.Generator:
    if isinstance(rng, np.random.Generator):
        return rng
    return np.random.default_rng(rng)


def random_furniture(rng: np.random.Generator | int | None = None,
                     kind: str | None = None) -> tuple[str, FurnitureDims]:
    """Sample (kind, dims) across the realistic `RANGES` (uniform per dimension;
    backs/arms/round seats with the kind's probabilities)."""
    g = as_rng(rng)
    if kind is None:
        kind = KINDS[int(g.integers(len(KINDS)))]
    r = RANGES[_check_kind(kind)]

    def u(name: str) -> float:
        lo, hi = r[name]
        return float(round(g.uniform(lo, hi), 4))

    seat_height, seat_width, seat_depth = u("seat_height"), u("seat_width"), u("seat_depth")
    back = u("back_height") if g.random() < r["p_back"] else 0.0
    arms = u("arm_height") if g.random() < r["p_arms"] else 0.0
    round_seat = bool(g.random() < r.get("p_round", 0.0))
    if round_seat:
        seat_depth = seat_width
    return kind, FurnitureDims(seat_height, seat_width, seat_depth, back, arms, round_seat)


@dataclass(frozen=True)
class FurnitureSample:
    split: str
    index: int
    kind: str
    dims: FurnitureDims

    def build(self) -> Furniture:
        return build_furniture(self.kind, self.dims)


_SPLIT_TAG = {"train": 0, "test": 1}


def split_rng(split: str, seed_base: int, *keys: int) -> np.random.Generator:
    """The generator of one object of a fixed split, seeded with (seed_base, split
    tag, *keys): train and test streams are disjoint by construction, and an
    object's draw does not depend on how many come after it."""
    if split not in _SPLIT_TAG:
        raise ValueError(f"split must be 'train' or 'test', got {split!r}")
    return np.random.default_rng([int(seed_base), _SPLIT_TAG[split], *keys])


def furniture_split(split: Literal["train", "test"], count: int, seed_base: int = 0,
                    kind: str | None = None) -> list[FurnitureSample]:
    """A deterministic list of `count` objects of one split. Object i of a split is
    drawn from its own generator seeded with (seed_base, split tag, i): the train
    and test seed streams are disjoint by construction, so a test object never
    appears in train, and list prefixes are stable (`count` 10 is the first 10 of
    `count` 30). Kinds cycle chair, stool, sofa unless `kind` is given."""
    split_rng(split, seed_base)  # a bad split fails even for count 0
    if count < 0:
        raise ValueError("count must be >= 0")
    out = []
    for i in range(int(count)):
        g = split_rng(split, seed_base, i)
        k = kind if kind is not None else KINDS[i % len(KINDS)]
        k, dims = random_furniture(g, k)
        out.append(FurnitureSample(split, i, k, dims))
    return out


__all__ = [
    "KINDS", "RANGES", "LIMITS", "SIT_TARGET_OFFSET", "TRAINED_SEAT_HEIGHTS", "SUPPORTED_SEAT_HEIGHTS",
    "TRAINED_SEAT_DEPTH_MAX",
    "TRAINED_SINGLE_SEAT_WIDTH_MAX", "FurnitureDims", "Part", "Seat", "Furniture",
    "FurnitureSample", "default_dims", "dims_from_spec", "dims_problems", "build_furniture",
    "random_furniture", "furniture_split", "split_rng", "as_rng", "convex_hull_2d", "pose_points", "yaw_quat",
    "seat_positions", "seat_number_error", "wrap_deg",
]
