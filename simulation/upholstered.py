"""Procedural upholstered furniture (issue 22): multi-cushion sofas (family
"cushion_sofa", not to be taken for simulation.furniture's one-cushion "sofa"),
loveseats, chaise sofas, L-shaped corner sofas, deep low club armchairs, ottomans
and benches, padded dining chairs.

Conventions as in simulation.furniture: metres, z up, the floor at z = 0; the object
frame has its origin on the floor under the centre of the main seat (a corner
sofa's main run, a chaise sofa's regular cushions), which faces +x.

Every piece is a set of convex parts (`ConvexPart`: rounded boxes, sheared boxes for
reclined backs, tapered legs, horizontal rolls for rolled arms), and no two parts
share a vertex. Written as a mesh (`mesh_bytes`, `mesh_object`) a piece therefore
splits into exactly its parts, each already convex, and the mesh path
(simulation.meshes: a connected piece that is convex is its own hull) gives its
exact collision geometry without a convex decomposition. That is how the pieces
reach MuJoCo, in serving (a `"kind": "mesh"` scene object) and in training
(`collision_hulls`, written by simulation.scene_model's one writer), so the two
build the same model.

Each piece lists its seats (`UpholsteredPiece.seats`, simulation.furniture.Seat
records, one per cushion a person sits on, numbered from the sitter's left and, on
a corner sofa, round the L from one end to the other), each facing its own way;
`seat` is the main run's whole seat, as a sofa's is in simulation.furniture. A
corner sofa's corner cushion and a chaise's long cushion are not seats: nothing in
front of the corner leaves room for the legs, and a chaise is for lying on.

`upholstered_split(split, count, family=...)` is the fixed train/test split, as
simulation.furniture.furniture_split: object i of a split comes from its own
generator seeded with (seed base, split, family, i), so the two splits never share
a piece; the club armchair is held out entirely (TEST_ONLY_FAMILIES), so one
family's shape is never trained on.
"""
from __future__ import annotations

import base64
import math
from dataclasses import dataclass, field, replace
from typing import Any, Literal, Sequence

import numpy as np
import trimesh

from simulation import furniture as F
from simulation import meshes as M
from simulation import scene_model as SM

FAMILIES: tuple[str, ...] = ("cushion_sofa", "loveseat", "chaise_sofa", "corner_sofa", "club_armchair", "ottoman",
                             "dining_chair")
# Never trained on: the eval measures how the policies carry over to a new shape. (The
# corner sofa was too until session 21: no other family has an L's turned run, and the
# sit policy sat on 0.14 of its held-out pieces' places.)
TEST_ONLY_FAMILIES: tuple[str, ...] = ("club_armchair",)
TRAIN_FAMILIES: tuple[str, ...] = tuple(f for f in FAMILIES if f not in TEST_ONLY_FAMILIES)
BACKLESS_FAMILIES: tuple[str, ...] = ("ottoman",)  # reached straight from anywhere, like a stool
# A stable number per family for the split's seeds (a family added later gets a new one).
_FAMILY_TAG = {"cushion_sofa": 1, "loveseat": 2, "chaise_sofa": 3, "corner_sofa": 4, "club_armchair": 5, "ottoman": 6,
               "dining_chair": 7}
MAX_PARTS = M.MAX_PIECES_SEPARATE  # beyond it the mesh path decomposes the whole mesh


# ---------------------------------------------------------------------------
# Parameters
# ---------------------------------------------------------------------------

# What build_piece accepts at all (metres, degrees); the random ranges are narrower.
LIMITS: dict[str, tuple[float, float]] = dict(
    seat_height=(0.2, 0.8), seat_depth=(0.3, 1.0), seat_width=(0.3, 2.5), cushion_width=(0.3, 1.0),
    cushions=(1, 6), cushions_b=(1, 4), cushion_thickness=(0.03, 0.3), cushion_gap=(0.002, 0.05),
    cushion_radius=(0.0, 0.1), back_height=(0.0, 0.9), back_angle_deg=(0.0, 30.0),
    back_cushion_thickness=(0.0, 0.3), back_frame_thickness=(0.04, 0.3), arm_width=(0.04, 0.4),
    arm_height=(0.0, 0.45), leg_height=(0.0, 0.3), chaise_depth=(0.9, 2.0), chaise_width=(0.5, 1.0),
)
CHOICES: dict[str, tuple] = dict(arm_style=("box", "rolled", "none"), side=("left", "right"),
                                 chaise_arm=(True, False))
INTEGER_PARAMS = ("cushions", "cushions_b")

_RUN = dict(seat_height=0.42, seat_depth=0.58, cushions=3, cushion_width=0.62, cushion_thickness=0.14,
            cushion_gap=0.008, cushion_radius=0.035, back_height=0.42, back_angle_deg=12.0,
            back_cushion_thickness=0.16, back_frame_thickness=0.12, arm_style="box", arm_width=0.18,
            arm_height=0.20, leg_height=0.08)
DEFAULTS: dict[str, dict[str, Any]] = {
    "cushion_sofa": dict(_RUN),
    "loveseat": dict(_RUN, cushions=2, cushion_width=0.56),
    "chaise_sofa": dict(_RUN, cushions=2, side="left", chaise_depth=1.45, chaise_width=0.68, chaise_arm=False),
    "corner_sofa": dict(_RUN, cushions=2, cushions_b=2, side="left"),
    "club_armchair": dict(_RUN, seat_height=0.36, seat_depth=0.60, cushions=1, cushion_width=0.56,
                          arm_width=0.26, arm_height=0.20, leg_height=0.04),
    "ottoman": dict(seat_height=0.43, seat_depth=0.55, seat_width=0.65, cushion_thickness=0.12,
                    cushion_radius=0.05, leg_height=0.08),
    "dining_chair": dict(seat_height=0.47, seat_depth=0.46, seat_width=0.46, cushion_thickness=0.06,
                         cushion_radius=0.02, back_height=0.45, back_angle_deg=8.0, arm_height=0.0, arm_width=0.06),
}


def _check_family(family: str) -> str:
    if family not in DEFAULTS:
        raise ValueError(f"unknown upholstered family {family!r}; expected one of {', '.join(FAMILIES)}")
    return family


def default_params(family: str) -> dict[str, Any]:
    return dict(DEFAULTS[_check_family(family)])


def params_problems(family: str, params: dict[str, Any]) -> list[tuple[str, str]]:
    """[(field, message)] for unknown fields and values outside LIMITS / CHOICES."""
    known = DEFAULTS[_check_family(family)]
    out = []
    for name, v in params.items():
        if name not in known:
            out.append((name, f"is not a {family} parameter (known: {', '.join(sorted(known))})"))
        elif name in CHOICES:
            if v not in CHOICES[name]:
                out.append((name, f"must be one of {', '.join(map(str, CHOICES[name]))} (got {v!r})"))
        else:
            lo, hi = LIMITS[name]
            ok = isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and lo <= v <= hi
            if ok and name in INTEGER_PARAMS and int(v) != v:
                ok = False
            if not ok:
                what = "a whole number" if name in INTEGER_PARAMS else "a number"
                out.append((name, f"must be {what} between {lo:g} and {hi:g} (got {v!r})"))
    return out


def _u(g: np.random.Generator, lo: float, hi: float) -> float:
    return float(round(g.uniform(lo, hi), 4))


def _run_style(g: np.random.Generator, p: dict) -> dict:
    """The looks every run family draws the same way: cushions, back, arms, legs."""
    p.update(cushion_thickness=_u(g, 0.10, 0.18), cushion_gap=_u(g, 0.004, 0.015), cushion_radius=_u(g, 0.02, 0.05),
             back_height=_u(g, 0.30, 0.50), back_angle_deg=_u(g, 0.0, 25.0),
             back_cushion_thickness=_u(g, 0.10, 0.20) if g.random() < 0.85 else 0.0,
             back_frame_thickness=_u(g, 0.08, 0.18), arm_style=str(g.choice(["box", "rolled"])),
             arm_width=_u(g, 0.10, 0.30), arm_height=_u(g, 0.12, 0.28),
             leg_height=_u(g, 0.03, 0.15) if g.random() < 0.8 else 0.0)
    return p


def random_params(family: str, rng: np.random.Generator | int | None = None) -> dict[str, Any]:
    """Parameters drawn across the family's realistic ranges: seat tops 0.30-0.50 m,
    seats up to 0.65 m deep, backs reclined 0-25 degrees; sofas 1.4-3.2 m overall
    with 2-4 cushions, loveseats 1.2-1.6 m with 2."""
    g = F.as_rng(rng)
    _check_family(family)
    p: dict[str, Any] = {}
    if family in ("cushion_sofa", "loveseat"):
        p = _run_style(g, p)
        overall = _u(g, 1.4, 3.2) if family == "cushion_sofa" else _u(g, 1.2, 1.6)
        arms = 2 * (p["arm_width"] + p["cushion_gap"])
        n = 2 if family == "loveseat" else int(np.clip(round((overall - arms) / 0.65), 2, 4))
        width = (overall - arms - (n - 1) * p["cushion_gap"]) / n
        if not 0.50 <= width <= 0.78:  # the arms took too much or too little: cushions first, then the arms
            width = float(np.clip(width, 0.50, 0.78))
            arm = (overall - n * width - (n + 1) * p["cushion_gap"]) / 2
            p["arm_width"] = round(float(np.clip(arm, 0.10, 0.30)), 4)
        p.update(cushions=n, cushion_width=round(width, 4),
                 seat_height=_u(g, 0.32, 0.46) if family == "cushion_sofa" else _u(g, 0.38, 0.48),
                 seat_depth=_u(g, 0.48, 0.65))
    elif family == "chaise_sofa":
        p = _run_style(g, p)
        p.update(cushions=int(g.integers(2, 4)), cushion_width=_u(g, 0.55, 0.72), seat_height=_u(g, 0.36, 0.46),
                 seat_depth=_u(g, 0.50, 0.62), side=str(g.choice(["left", "right"])),
                 chaise_depth=_u(g, 1.25, 1.60), chaise_width=_u(g, 0.60, 0.78), chaise_arm=bool(g.random() < 0.5))
    elif family == "corner_sofa":
        p = _run_style(g, p)
        n = int(g.integers(2, 4))
        p.update(cushions=n, cushions_b=min(int(g.integers(1, 4)), 5 - n),  # five places at most: 32 parts
                 cushion_width=_u(g, 0.55, 0.72), seat_height=_u(g, 0.36, 0.46), seat_depth=_u(g, 0.50, 0.62),
                 side=str(g.choice(["left", "right"])))
    elif family == "club_armchair":
        p = _run_style(g, p)
        p.update(cushions=1, cushion_width=_u(g, 0.50, 0.60), seat_height=_u(g, 0.30, 0.40),
                 seat_depth=_u(g, 0.52, 0.65), arm_width=_u(g, 0.18, 0.30), arm_height=_u(g, 0.14, 0.26),
                 back_angle_deg=_u(g, 5.0, 20.0), back_cushion_thickness=_u(g, 0.12, 0.20),
                 leg_height=_u(g, 0.0, 0.06))
    elif family == "ottoman":
        bench = g.random() < 0.4
        p.update(seat_height=_u(g, 0.36, 0.48), cushion_thickness=_u(g, 0.08, 0.16), cushion_radius=_u(g, 0.03, 0.06),
                 leg_height=_u(g, 0.04, 0.14) if g.random() < 0.6 else 0.0,
                 seat_width=_u(g, 1.0, 1.8) if bench else _u(g, 0.45, 0.80),
                 seat_depth=_u(g, 0.38, 0.50) if bench else _u(g, 0.45, 0.65))
        # no back to say where the front is: one sits across the shorter side
        p["seat_width"], p["seat_depth"] = max(p["seat_width"], p["seat_depth"]), min(p["seat_width"], p["seat_depth"])
    else:  # dining_chair
        p.update(seat_height=_u(g, 0.44, 0.50), seat_depth=_u(g, 0.42, 0.50), seat_width=_u(g, 0.42, 0.50),
                 cushion_thickness=_u(g, 0.04, 0.08), cushion_radius=_u(g, 0.012, 0.03),
                 back_height=_u(g, 0.35, 0.55), back_angle_deg=_u(g, 0.0, 15.0),
                 arm_height=_u(g, 0.18, 0.25) if g.random() < 0.25 else 0.0, arm_width=_u(g, 0.05, 0.08))
    return p


# ---------------------------------------------------------------------------
# Convex parts
# ---------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class ConvexPart:
    """One convex piece: the vertices of its hull (object frame)."""

    name: str
    points: np.ndarray  # (N, 3)
    hull: trimesh.Trimesh = field(repr=False)

    @staticmethod
    def of(name: str, points: np.ndarray) -> "ConvexPart":
        hull = trimesh.convex.convex_hull(np.asarray(points, dtype=float))
        return ConvexPart(name, np.asarray(hull.vertices, dtype=float), hull)

    def mesh(self) -> trimesh.Trimesh:
        return self.hull.copy()

    @property
    def z_range(self) -> tuple[float, float]:
        return (float(self.points[:, 2].min()), float(self.points[:, 2].max()))

    def footprint(self) -> np.ndarray:
        """Counter-clockwise floor polygon (N, 2) of the part, as simulation.furniture.Part's."""
        return F.convex_hull_2d(self.points[:, :2])

    def posed(self, position: Sequence[float], yaw_deg: float) -> "ConvexPart":
        """The part moved by an object pose (a rigid move keeps the hull: no new qhull)."""
        position = list(position) + [0.0] * (3 - len(position))
        hull = trimesh.Trimesh(vertices=F.pose_points(np.asarray(self.hull.vertices), position, yaw_deg),
                               faces=self.hull.faces, process=False)
        return ConvexPart(self.name, np.asarray(hull.vertices), hull)


def _rounded_box_points(lo: Sequence[float], hi: Sequence[float], radius: float, segments: int = 2) -> np.ndarray:
    """A box with its edges rounded (the hull of a sphere in each corner)."""
    lo, hi = np.asarray(lo, dtype=float), np.asarray(hi, dtype=float)
    if np.any(hi - lo < 1e-3):
        raise ValueError(f"a part from {lo.round(3).tolist()} to {hi.round(3).tolist()} has no volume")
    r = float(min(radius, 0.45 * np.min(hi - lo)))
    if r < 1e-3:
        return np.array([[(lo, hi)[i][0], (lo, hi)[j][1], (lo, hi)[k][2]] for i in (0, 1) for j in (0, 1) for k in (0, 1)])
    a = np.linspace(0.0, math.pi / 2, segments + 1)
    d = np.unique(np.round([[math.cos(e) * math.cos(z), math.cos(e) * math.sin(z), math.sin(e)] for e in a for z in a],
                           12), axis=0)
    pts = []
    for s in ((sx, sy, sz) for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)):
        s = np.array(s, dtype=float)
        pts.append(np.where(s > 0, hi - r, lo + r) + r * d * s)
    return np.concatenate(pts)


def _rounded_box(name: str, lo, hi, radius: float) -> ConvexPart:
    return ConvexPart.of(name, _rounded_box_points(lo, hi, radius))


def _sheared(name: str, points: np.ndarray, z0: float, angle_deg: float) -> ConvexPart:
    """Points leaned back (towards -x) by `angle_deg` about the line z = z0: a
    reclined back keeps horizontal top and bottom faces (an affine map keeps it convex)."""
    p = np.array(points, dtype=float)
    p[:, 0] -= (p[:, 2] - z0) * math.tan(math.radians(angle_deg))
    return ConvexPart.of(name, p)


def _leg(name: str, x: float, y: float, z1: float, top: float = 0.026, bottom: float = 0.018) -> ConvexPart:
    """A tapered square leg from the floor to z1."""
    pts = [(x + sx * h, y + sy * h, z) for z, h in ((0.0, bottom), (z1, top)) for sx in (-1, 1) for sy in (-1, 1)]
    return ConvexPart.of(name, np.array(pts))


def _roll(name: str, x0: float, x1: float, y: float, z: float, radius: float, segments: int = 14) -> ConvexPart:
    """A horizontal cylinder along x: the roll on top of a rolled arm."""
    t = np.arange(segments) * (2 * math.pi / segments)
    ring = np.stack([y + radius * np.cos(t), z + radius * np.sin(t)], axis=1)
    pts = [(x, a, b) for x in (x0, x1) for a, b in ring]
    return ConvexPart.of(name, np.array(pts))


# ---------------------------------------------------------------------------
# The piece
# ---------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class UpholsteredPiece:
    family: str
    params: dict
    parts: tuple[ConvexPart, ...]
    seat: F.Seat  # the main run's whole seat
    seats: tuple[F.Seat, ...]  # one per place, from the sitter's left
    visual: trimesh.Trimesh = field(repr=False)

    @property
    def kind(self) -> str:
        """The family: what the evals break their figures down by (as a furniture kind)."""
        return self.family

    def bounds(self) -> np.ndarray:
        pts = np.concatenate([p.points for p in self.parts])
        return np.stack([pts.min(axis=0), pts.max(axis=0)])

    def bounding_box_corners(self) -> np.ndarray:
        """The 8 corners (8, 3) of the object-frame bounding box, x fastest, then y, then z."""
        return SM.box_corners(*self.bounds())

    def footprint(self) -> np.ndarray:
        """Counter-clockwise convex floor polygon (N, 2) covering every part."""
        return F.convex_hull_2d(np.concatenate([p.footprint() for p in self.parts]))


@dataclass(frozen=True)
class _Slot:
    """A cushion position along a run (y from its low to its high edge, depth along x)."""

    y_lo: float
    y_hi: float
    depth: float
    place: bool = True  # a person sits here (not a corner or a chaise)
    seat_cushion: bool = True  # False: only its back cushion belongs to this run (a corner sofa's corner)


def _run(p: dict, slots: list[_Slot], *, arm_left: bool, arm_right: bool, tag: str,
         back_extra: tuple[float, float] = (0.0, 0.0), legs: tuple[str, ...] = ("left", "right")
         ) -> tuple[list[ConvexPart], list[F.Seat]]:
    """Parts and places of one straight run of cushions facing +x (the run's frame:
    regular cushions from x = -depth/2 to +depth/2, +y the sitter's left).
    `back_extra` (left, right): how far the back frame reaches past the last slot at
    an end without an arm (where another run's back meets it); `legs`: the ends
    that stand on legs of their own (a corner sofa's second run rests on the main
    run's at the corner)."""
    h, sd, ct, r, g = p["seat_height"], p["seat_depth"], p["cushion_thickness"], p["cushion_radius"], p["cushion_gap"]
    lh = _leg_height(p)
    bh, ba, bct, bft = p["back_height"], p["back_angle_deg"], p["back_cushion_thickness"], p["back_frame_thickness"]
    style, aw, ah = p["arm_style"], p["arm_width"], p["arm_height"]
    deck = h - ct
    x_back = -sd / 2  # back edge of the seat cushions
    x_frame = x_back - g - (bct + 0.004 if bct > 0 else 0.0)  # front of the back frame at deck height
    arms = {"left": arm_left and style != "none" and ah > 0, "right": arm_right and style != "none" and ah > 0}
    y_max, y_min = max(s.y_hi for s in slots), min(s.y_lo for s in slots)
    outer_l = y_max + (g + aw if arms["left"] else 0.01 + back_extra[0])
    outer_r = y_min - (g + aw if arms["right"] else 0.01 + back_extra[1])
    parts: list[ConvexPart] = []
    places: list[F.Seat] = []
    cushions = [s for s in slots if s.seat_cushion]
    for k, s in enumerate(cushions):
        parts.append(_rounded_box(f"{tag}seat_cushion{k}", (x_back, s.y_lo, deck), (x_back + s.depth, s.y_hi, h), r))
        if s.place:
            places.append(F.Seat(center=(x_back + s.depth / 2, (s.y_lo + s.y_hi) / 2, h), facing_yaw_deg=0.0,
                                 height=h, depth=s.depth, width=s.y_hi - s.y_lo, front_offset=s.depth / 2))
    if bh > 0:
        for k, s in enumerate(slots):
            if bct > 0:
                box = _rounded_box_points((x_back - g - bct, s.y_lo, deck + 0.003), (x_back - g, s.y_hi, h + bh - 0.015), r)
                parts.append(_sheared(f"{tag}back_cushion{k}", box, deck, ba))
        top = h + bh - (0.06 if bct > 0 else 0.0)
        frame = _rounded_box_points((x_frame - bft, outer_r, lh), (x_frame, outer_l, top), 0.02)
        parts.append(_sheared(f"{tag}back", frame, deck, ba))
    # the deck under the cushions, into the arms and the back frame (hidden there)
    base_r = y_min - (g + aw / 2 if arms["right"] else 0.0)
    base_l = y_max + (g + aw / 2 if arms["left"] else 0.0)
    base_back = x_frame - (bft / 2 if bh > 0 else 0.0)
    parts.append(_rounded_box(f"{tag}base", (base_back, base_r, lh), (sd / 2 - 0.008, base_l, deck - 0.003), 0.015))
    for k, s in enumerate(cushions):  # a deeper cushion (a chaise) has its own deck in front
        if s.depth > sd + 0.05:
            parts.append(_rounded_box(f"{tag}chaise_base{k}", (sd / 2 - 0.05, s.y_lo + 0.01, lh),
                                      (x_back + s.depth - 0.008, s.y_hi - 0.01, deck - 0.003), 0.015))
    x_arm_back = x_frame - bft if bh > 0 else x_back
    for side, sign in (("left", 1.0), ("right", -1.0)):
        if not arms[side]:
            continue
        end = [s for s in cushions if (s.y_hi if sign > 0 else s.y_lo) == (y_max if sign > 0 else y_min)]
        x_front = x_back + (max(s.depth for s in end) if end else sd) + 0.02
        inner = (y_max + g) if sign > 0 else (y_min - g)
        if style == "rolled":
            roll_r = 0.55 * aw
            y_roll = inner + sign * roll_r
            riser = sorted((inner, inner + sign * 0.85 * aw))
            parts.append(_rounded_box(f"{tag}arm_{side}", (x_arm_back, riser[0], lh),
                                      (x_front - 0.01, riser[1], h + ah - roll_r), 0.02))
            parts.append(_roll(f"{tag}arm_roll_{side}", x_arm_back + 0.01, x_front + 0.02, y_roll, h + ah - roll_r,
                               roll_r))
        else:
            y0, y1 = sorted((inner, inner + sign * aw))
            parts.append(_rounded_box(f"{tag}arm_{side}", (x_arm_back, y0, lh), (x_front, y1, h + ah),
                                      min(0.05, aw / 3, ah / 2 + 0.01)))
    if lh > 0:
        x_legs = (sd / 2 - 0.06, base_back + 0.06)
        ys = [y for end, y in (("left", outer_l - 0.06), ("right", outer_r + 0.06)) if end in legs]
        if outer_l - outer_r > 2.2:  # a long run sags without middle legs
            ys.append((outer_l + outer_r) / 2)
        for i, x in enumerate(x_legs):
            for j, y in enumerate(ys):
                parts.append(_leg(f"{tag}leg{i}{j}", x, y, lh + 0.012))
        for k, s in enumerate(cushions):
            if s.depth > sd + 0.05:
                for j, y in enumerate((s.y_lo + 0.06, s.y_hi - 0.06)):
                    parts.append(_leg(f"{tag}chaise_leg{k}{j}", x_back + s.depth - 0.06, y, lh + 0.012))
    return parts, places


def _leg_height(p: dict) -> float:
    """Legs lower than 2 cm are a plinth to the floor; the deck under the cushions
    keeps at least 6 cm of its own."""
    lh = p["leg_height"] if p["leg_height"] >= 0.02 else 0.0
    return max(0.0, min(lh, p["seat_height"] - p["cushion_thickness"] - 0.06))


def _slots_centred(n: int, width: float, gap: float, depth: float) -> list[_Slot]:
    """n places side by side, their span centred on y = 0, from left (+y) to right."""
    span = n * width + (n - 1) * gap
    out = []
    for k in range(n):
        hi = span / 2 - k * (width + gap)
        out.append(_Slot(hi - width, hi, depth))
    return out


def _straight(p: dict, *, chaise: bool = False) -> tuple[list[ConvexPart], list[F.Seat]]:
    slots = _slots_centred(int(p["cushions"]), p["cushion_width"], p["cushion_gap"], p["seat_depth"])
    arm_left = arm_right = True
    if chaise:
        g, w = p["cushion_gap"], p["chaise_width"]
        if p["side"] == "left":
            hi = slots[0].y_hi + g + w
            slots = [_Slot(hi - w, hi, p["chaise_depth"], place=False)] + slots
            arm_left = bool(p["chaise_arm"])
        else:
            lo = slots[-1].y_lo - g - w
            slots = slots + [_Slot(lo, lo + w, p["chaise_depth"], place=False)]
            arm_right = bool(p["chaise_arm"])
    return _run(p, slots, arm_left=arm_left, arm_right=arm_right, tag="")


def _corner(p: dict) -> tuple[list[ConvexPart], list[F.Seat]]:
    """An L: the main run (facing +x) with a corner cushion at one end, and a second
    run from the corner forward, facing across the L towards the main run's far end."""
    g, sd, cw = p["cushion_gap"], p["seat_depth"], p["cushion_width"]
    s = 1.0 if p["side"] == "left" else -1.0
    a_slots = _slots_centred(int(p["cushions"]), cw, g, sd)
    if s > 0:
        hi = a_slots[0].y_hi + g + sd
        corner = _Slot(hi - sd, hi, sd, place=False)
        a_slots = [corner] + a_slots
    else:
        lo = a_slots[-1].y_lo - g - sd
        corner = _Slot(lo, lo + sd, sd, place=False)
        a_slots = a_slots + [corner]
    bct, bft = p["back_cushion_thickness"], p["back_frame_thickness"]
    back_depth = g + (bct + 0.004 if bct > 0 else 0.0) + bft if p["back_height"] > 0 else 0.0
    a_parts, a_places = _run(p, a_slots, arm_left=s < 0, arm_right=s > 0, tag="a_",
                             back_extra=(back_depth, 0.0) if s > 0 else (0.0, back_depth))
    # The second run in its own frame: x across its depth (facing +x), y along it; its
    # frame turns by -90 degrees (corner on the left) so that its +x faces -y.
    yaw_b = -90.0 * s
    y_corner = (corner.y_lo + corner.y_hi) / 2
    # In run B's frame the corner occupies y in [-sd/2, sd/2] (world x), and the
    # places run on from it towards the far end (world +x), which is B's +y when s > 0.
    b_slots = [_Slot(-sd / 2, sd / 2, sd, place=False, seat_cushion=False)]
    for k in range(int(p["cushions_b"])):
        lo = sd / 2 + g + k * (cw + g)
        b_slots.append(_Slot(lo, lo + cw, sd) if s > 0 else _Slot(-lo - cw, -lo, sd))
    b_parts, b_places = _run(p, sorted(b_slots, key=lambda q: -q.y_hi), arm_left=s > 0, arm_right=s < 0, tag="b_",
                             back_extra=(0.0, back_depth) if s > 0 else (back_depth, 0.0),
                             legs=("left",) if s > 0 else ("right",))
    b_parts = [q.posed((0.0, y_corner, 0.0), yaw_b) for q in b_parts]
    b_places = [q.posed((0.0, y_corner, 0.0), yaw_b) for q in b_places]
    # Round the L from one end to the other, each run from its sitter's left: with
    # the corner on the main run's left, the second run's far end comes first.
    places = b_places + a_places if s > 0 else a_places + b_places
    return a_parts + b_parts, places


def _ottoman(p: dict) -> tuple[list[ConvexPart], list[F.Seat]]:
    h, d, w, ct, r = p["seat_height"], p["seat_depth"], p["seat_width"], p["cushion_thickness"], p["cushion_radius"]
    lh = _leg_height(p)
    deck = h - ct
    parts = [_rounded_box("top", (-d / 2, -w / 2, deck), (d / 2, w / 2, h), r),
             _rounded_box("base", (-d / 2 + 0.012, -w / 2 + 0.012, lh), (d / 2 - 0.012, w / 2 - 0.012, deck - 0.003),
                          0.015)]
    if lh > 0:
        for i, x in enumerate((d / 2 - 0.05, -d / 2 + 0.05)):
            for j, y in enumerate((w / 2 - 0.05, -w / 2 + 0.05)):
                parts.append(_leg(f"leg{i}{j}", x, y, lh + 0.012))
    whole = F.Seat(center=(0.0, 0.0, h), facing_yaw_deg=0.0, height=h, depth=d, width=w, front_offset=d / 2)
    return parts, list(F.seat_positions(whole))  # a bench seats several


def _dining_chair(p: dict) -> tuple[list[ConvexPart], list[F.Seat]]:
    h, d, w, ct, r = p["seat_height"], p["seat_depth"], p["seat_width"], p["cushion_thickness"], p["cushion_radius"]
    bh, ba, ah, aw = p["back_height"], p["back_angle_deg"], p["arm_height"], p["arm_width"]
    board = (h - ct - 0.028, h - ct - 0.003)  # the seat board under the pad
    parts = [_rounded_box("seat_pad", (-d / 2, -w / 2, h - ct), (d / 2, w / 2, h), r),
             ConvexPart.of("seat_board", _rounded_box_points((-d / 2 + 0.012, -w / 2 + 0.012, board[0]),
                                                             (d / 2 - 0.012, w / 2 - 0.012, board[1]), 0.0))]
    for i, x in enumerate((d / 2 - 0.035, -d / 2 + 0.02)):
        for j, y in enumerate((w / 2 - 0.035, -w / 2 + 0.035)):
            parts.append(_leg(f"leg{i}{j}", x, y, board[0] + 0.006, top=0.02, bottom=0.015))
    # the back: an upholstered panel on two posts rising from the back legs, reclined
    panel = _rounded_box_points((-d / 2 - 0.062, -w / 2 + 0.02, h + 0.05), (-d / 2 - 0.006, w / 2 - 0.02, h + bh), 0.02)
    parts.append(_sheared("back_panel", panel, h, ba))
    for j, y in enumerate((w / 2 - 0.035, -w / 2 + 0.035)):
        post = [(x, y + sy * 0.017, z) for x in (-d / 2 - 0.018, -d / 2 + 0.016)
                for sy in (-1, 1) for z in (board[0] - 0.01, h + bh - 0.03)]
        parts.append(_sheared(f"back_post{j}", np.array(post), h, ba))
    if ah > 0:
        for side, sign in (("l", 1.0), ("r", -1.0)):
            y0, y1 = sorted((sign * (w / 2 + 0.006), sign * (w / 2 + 0.006 + aw)))
            parts.append(_rounded_box(f"arm_{side}", (-d / 2 - 0.03, y0, h + ah - 0.045), (d / 2 - 0.02, y1, h + ah),
                                      0.015))
            parts.append(_leg(f"arm_post_{side}", d / 2 - 0.06, (y0 + y1) / 2, h + ah - 0.03, top=0.014, bottom=0.016))
    return parts, [F.Seat(center=(0.0, 0.0, h), facing_yaw_deg=0.0, height=h, depth=d, width=w, front_offset=d / 2)]


def _check_parts(family: str, parts: Sequence[ConvexPart]) -> None:
    """No two parts may share a vertex (the mesh path would merge them into one
    non-convex piece), and the mesh path separates at most MAX_PARTS pieces."""
    if len(parts) > MAX_PARTS:
        raise ValueError(f"{family} has {len(parts)} parts; the mesh path keeps at most {MAX_PARTS} apart")
    keys = np.concatenate([np.round(p.points, 6) for p in parts])
    owner = np.concatenate([np.full(len(p.points), k) for k, p in enumerate(parts)])
    _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    shared = owner[first[inverse.ravel()]] != owner
    if shared.any():
        k = int(np.flatnonzero(shared)[0])
        raise ValueError(f"{family}: parts {parts[owner[first[inverse.ravel()[k]]]].name} and {parts[owner[k]].name} "
                         f"share a vertex at {keys[k].tolist()}")


def build_piece(family: str, params: dict[str, Any] | None = None) -> UpholsteredPiece:
    """Parts, seats and visual mesh of a family piece (object frame); `params`
    override the family's defaults. ValueError naming the field for a bad value."""
    p = default_params(family)
    if params:
        problems = params_problems(family, dict(params))
        if problems:
            name, msg = problems[0]
            raise ValueError(f"{family} {name} {msg}")
        p.update(params)
    if family in ("cushion_sofa", "loveseat", "club_armchair"):
        parts, seats = _straight(p)
    elif family == "chaise_sofa":
        parts, seats = _straight(p, chaise=True)
    elif family == "corner_sofa":
        parts, seats = _corner(p)
    elif family == "ottoman":
        parts, seats = _ottoman(p)
    else:
        parts, seats = _dining_chair(p)
    _check_parts(family, parts)
    main = [s for s in seats if abs(s.facing_yaw_deg) < 1e-9] if family == "corner_sofa" else seats
    seat = _whole_seat(main)
    visual = trimesh.util.concatenate([q.mesh() for q in parts])
    return UpholsteredPiece(family=family, params=p, parts=tuple(parts), seat=seat, seats=tuple(seats), visual=visual)


def _whole_seat(places: Sequence[F.Seat]) -> F.Seat:
    """The seat spanning a run's places (all facing +x in the object frame)."""
    if len(places) == 1:
        return places[0]
    lo = min(s.center[1] - s.width / 2 for s in places)
    hi = max(s.center[1] + s.width / 2 for s in places)
    first = places[0]
    return replace(first, center=(first.center[0], (lo + hi) / 2, first.center[2]), width=hi - lo)


# ---------------------------------------------------------------------------
# Random pieces and the fixed train/test split
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class PieceSample:
    split: str
    index: int
    family: str
    params: dict

    def build(self) -> UpholsteredPiece:
        return build_piece(self.family, self.params)


def split_families(split: str) -> tuple[str, ...]:
    return TRAIN_FAMILIES if split == "train" else FAMILIES


def upholstered_split(split: Literal["train", "test"], count: int, seed_base: int = 0,
                      family: str | None = None) -> list[PieceSample]:
    """A deterministic list of `count` pieces of one split: piece i is drawn from its
    own generator seeded with (seed_base, split, family, i), so train and test never
    share one and prefixes are stable. Families cycle through the split's own
    (TEST_ONLY_FAMILIES are in the test split only) unless `family` is given."""
    F.split_rng(split, seed_base)  # a bad split fails even for count 0
    if count < 0:
        raise ValueError("count must be >= 0")
    if family is not None:
        _check_family(family)
        if family not in split_families(split):
            raise ValueError(f"{family} is held out for test: it has no train pieces")
    names = split_families(split)
    out = []
    for i in range(int(count)):
        fam = family if family is not None else names[i % len(names)]
        g = F.split_rng(split, seed_base, _FAMILY_TAG[fam], i)
        out.append(PieceSample(split, i, fam, random_params(fam, g)))
    return out


# ---------------------------------------------------------------------------
# The mesh path
# ---------------------------------------------------------------------------

UNITS = {"m": 1.0, "cm": 100.0, "mm": 1000.0}


def mesh_bytes(piece: UpholsteredPiece, fmt: Literal["obj", "glb", "stl"] = "obj", unit: str = "m",
               up_axis: Literal["z", "y"] = "z") -> bytes:
    """The piece as a mesh file, as a modelling tool would export it: in `unit`
    (m, cm, mm), `up_axis` y turning it y-up (a GLB is always y-up, as glTF defines);
    simulation.meshes reads it back with `scale` 1/unit and the same up_axis."""
    if unit not in UNITS:
        raise ValueError(f"unit must be one of {', '.join(UNITS)}")
    v = np.asarray(piece.visual.vertices, dtype=float) * UNITS[unit]
    if up_axis == "y" or fmt == "glb":
        v = v @ M.Y_UP_TO_Z_UP  # the inverse (transpose) of the loader's turn
    out = trimesh.Trimesh(vertices=v, faces=piece.visual.faces, process=False)
    raw = out.export(file_type=fmt)
    return raw.encode() if isinstance(raw, str) else raw


def mesh_object(piece: UpholsteredPiece, object_id: str, position: Sequence[float] = (0.0, 0.0, 0.0),
                yaw_deg: float = 0.0, fmt: Literal["obj", "glb", "stl"] = "obj", unit: str = "m",
                up_axis: Literal["z", "y"] = "z") -> dict:
    """A `"kind": "mesh"` scene object (services.schemas.MeshObject) carrying the piece."""
    obj: dict[str, Any] = {"id": object_id, "kind": "mesh",
                           "pose": {"position": [float(c) for c in position], "yaw_deg": float(yaw_deg)},
                           "mesh": {"data": base64.b64encode(mesh_bytes(piece, fmt, unit, up_axis)).decode(),
                                    "format": fmt}}
    if unit != "m":
        obj["scale"] = 1.0 / UNITS[unit]
    if up_axis == "y" and fmt != "glb":
        obj["up_axis"] = "y"
    return obj


def collision_hulls(piece: UpholsteredPiece) -> list[trimesh.Trimesh]:
    """The piece's collision hulls as serving makes them from its mesh (simulation.meshes:
    load, then one hull per convex connected piece), so a training model built from
    them is the serving model of the same mesh object."""
    return M.load_mesh_object(mesh_object(piece, "piece")).hulls(cache=False)


__all__ = [
    "FAMILIES", "TRAIN_FAMILIES", "TEST_ONLY_FAMILIES", "BACKLESS_FAMILIES", "LIMITS", "CHOICES", "DEFAULTS",
    "ConvexPart", "UpholsteredPiece", "PieceSample", "default_params", "params_problems", "random_params",
    "build_piece", "upholstered_split", "split_families", "mesh_bytes", "mesh_object", "collision_hulls",
]


# ---------------------------------------------------------------------------
# A look at the families
# ---------------------------------------------------------------------------

FABRIC_RGBA = (0.46, 0.52, 0.60, 1.0)  # the figure only: the served models keep scene_model's mesh colour


def render_families(out: str, size: int = 240, columns: int = 4, split: str = "test", index: int = 0) -> None:
    """One frame of piece `index` of each family's `split` (as the serving scene
    model holds it: its collision hulls), the character standing beside it for
    scale and a red dot on each place's sit target, into a contact sheet PNG."""
    import mujoco

    from simulation import humanoid as H
    from simulation.render import contact_sheet, render_frames, save_png

    images = []
    for family in split_families(split):
        piece = upholstered_split(split, index + 1, family=family)[index].build()
        assets, geoms, _ = SM.hull_geoms_xml(collision_hulls(piece), "piece")
        dots = [f'    <site name="place{k}" pos="{s.sit_target()[0]:.4f} {s.sit_target()[1]:.4f} '
                f'{s.sit_target()[2]:.4f}" size="0.035" rgba="0.85 0.15 0.1 1"/>' for k, s in enumerate(piece.seats)]
        model = mujoco.MjModel.from_xml_string(H.humanoid_mjcf("\n".join(geoms + dots), asset_extra="\n".join(assets)))
        for g in range(model.ngeom):
            if model.geom(g).name.startswith(SM.GEOM_PREFIX):
                model.geom_rgba[g] = FABRIC_RGBA
        lo, hi = piece.bounds()
        # the character stands clear of the piece, behind its right-hand end, facing the way it does
        qpos = H.standing_qpos(float(lo[0]) - 0.25, float(lo[1]) - 0.3, 0.0)
        centre = np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, 0.45])
        reach = float(np.max(hi[:2] - lo[:2]))
        images += render_frames(model, qpos[None], width=size, height=size, distance=1.1 * reach + 1.5,
                                elevation=-28.0, azimuth=215.0, lookat=centre)
    save_png(contact_sheet(images, columns=columns), out)


if __name__ == "__main__":
    import argparse

    parser = argparse.ArgumentParser(description="a contact sheet of the upholstered families")
    parser.add_argument("--out", required=True)
    parser.add_argument("--size", type=int, default=240)
    parser.add_argument("--split", choices=["train", "test"], default="test")
    parser.add_argument("--index", type=int, default=0)
    a = parser.parse_args()
    render_families(a.out, a.size, split=a.split, index=a.index)
