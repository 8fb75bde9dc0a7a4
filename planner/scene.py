"""Scene objects as walking obstacles and seats, in world coordinates.

`object_footprints(obj)` gives the world-space convex floor polygons of the part
of an object inside the character's height band (default z in [0.05, 1.8] m):
furniture parts (boxes / cylinders from `simulation.furniture`), boxes, and the
convex hulls of user meshes (`simulation.meshes`), each hull cut exactly to the band.
Objects may be plain dicts (scene JSON) or the `services.schemas` models.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Any, Iterable, Sequence

import numpy as np

from planner.grid import DEFAULT_BAND
from services.errors import InputError
from simulation.furniture import (Furniture, Seat, build_furniture, convex_hull_2d, dims_from_spec, pose_points,
                                  seat_number_error)

FURNITURE_KINDS = ("chair", "stool", "sofa")


def get(obj: Any, name: str, default: Any = None) -> Any:
    """Field of a dict or a model."""
    if obj is None:
        return default
    if isinstance(obj, dict):
        return obj.get(name, default)
    return getattr(obj, name, default)


def object_pose(obj: Any) -> tuple[tuple[float, float, float], float]:
    pose = get(obj, "pose") or {}
    pos = list(get(pose, "position", (0.0, 0.0, 0.0)) or (0.0, 0.0, 0.0))
    pos = [float(v) for v in pos] + [0.0] * (3 - len(pos))
    return (pos[0], pos[1], pos[2]), float(get(pose, "yaw_deg", 0.0) or 0.0)


def _dims_key(dims: Any) -> tuple:
    if dims is None:
        return ()
    if hasattr(dims, "model_dump"):
        dims = dims.model_dump()
    return tuple(sorted((k, v) for k, v in dict(dims).items() if v is not None))


@lru_cache(maxsize=256)
def _furniture_cached(kind: str, dims_key: tuple) -> Furniture:
    return build_furniture(kind, dims_from_spec(kind, dict(dims_key)))


def object_furniture(obj: Any, loc: Sequence = ()) -> Furniture:
    """The built furniture of a chair / stool / sofa object (object frame)."""
    kind = get(obj, "kind")
    key = _dims_key(get(obj, "dims"))
    try:
        return _furniture_cached(kind, key)
    except InputError as exc:  # re-raise with the object's location
        raise InputError(list(loc) + exc.loc, exc.msg) from None


def _mesh_asset(obj: Any, loc: Sequence):
    from simulation.meshes import load_mesh_object

    return load_mesh_object(obj, loc)


# ---------------------------------------------------------------------------
# Slicing to the height band
# ---------------------------------------------------------------------------


def hull_band_polygon(vertices: np.ndarray, edges: np.ndarray, z0: float, z1: float) -> np.ndarray | None:
    """Floor projection of a convex polytope cut to z0 <= z <= z1: the 2D hull of
    its vertices inside the slab and its edges' crossings of the two planes."""
    v = np.asarray(vertices, dtype=float)
    if v[:, 2].max() < z0 or v[:, 2].min() > z1:
        return None
    pts = [v[(v[:, 2] >= z0) & (v[:, 2] <= z1), :2]]
    e = np.asarray(edges, dtype=np.int64)
    a, b = v[e[:, 0]], v[e[:, 1]]
    for z in (z0, z1):
        cross = (a[:, 2] - z) * (b[:, 2] - z) < 0
        if np.any(cross):
            aa, bb = a[cross], b[cross]
            t = (z - aa[:, 2]) / (bb[:, 2] - aa[:, 2])
            pts.append(aa[:, :2] + t[:, None] * (bb[:, :2] - aa[:, :2]))
    p = np.concatenate(pts)
    if len(p) == 0:
        return None
    return convex_hull_2d(p)


def object_footprints(obj: Any, z_band: Sequence[float] = DEFAULT_BAND, loc: Sequence = ()) -> list[np.ndarray]:
    """World-space convex polygons (each (K, 2), counter-clockwise) of the parts of
    `obj` that reach into the band z0 <= z <= z1."""
    z0, z1 = float(z_band[0]), float(z_band[1])
    kind = get(obj, "kind")
    pos, yaw = object_pose(obj)
    loc = list(loc)
    out: list[np.ndarray] = []
    if kind in FURNITURE_KINDS:
        f = object_furniture(obj, loc)
        for part in f.parts:
            lo, hi = part.z_range
            if hi + pos[2] < z0 or lo + pos[2] > z1:
                continue
            out.append(pose_points(part.footprint(), pos, yaw))
    elif kind == "box":
        size = get(obj, "size")
        try:
            sx, sy, sz = (float(v) for v in size)
        except (TypeError, ValueError):
            raise InputError(loc + ["size"], "must be [sx, sy, sz]") from None
        if not all(math.isfinite(v) and v > 0 for v in (sx, sy, sz)):
            raise InputError(loc + ["size"], "must be positive and finite")
        if pos[2] + sz >= z0 and pos[2] <= z1:
            hx, hy = sx / 2, sy / 2
            rect = np.array([[hx, hy], [-hx, hy], [-hx, -hy], [hx, -hy]])
            out.append(pose_points(rect, pos, yaw))
    elif kind == "mesh":
        asset = _mesh_asset(obj, loc)
        for hull in asset.hulls():
            v = pose_points(np.asarray(hull.vertices, dtype=float), pos, yaw)
            poly = hull_band_polygon(v, hull.edges_unique, z0, z1)
            if poly is not None and len(poly):
                out.append(poly)
    else:
        raise InputError(loc + ["kind"], f"unknown object kind {kind!r}")
    return out


@dataclass(frozen=True)
class Obstacle:
    object_id: str
    index: int
    polygon: np.ndarray


def scene_obstacles(objects: Iterable[Any], z_band: Sequence[float] = DEFAULT_BAND,
                    loc: Sequence = ("scene", "objects")) -> list[Obstacle]:
    out = []
    for i, obj in enumerate(objects):
        for poly in object_footprints(obj, z_band, list(loc) + [i]):
            out.append(Obstacle(str(get(obj, "id", i)), i, poly))
    return out


# ---------------------------------------------------------------------------
# Seats
# ---------------------------------------------------------------------------


def _seat_and_places(obj: Any, loc: Sequence) -> tuple[Seat, tuple[Seat, ...]]:
    """An object's whole seat and its places (object frame; one place: the whole)."""
    kind = get(obj, "kind")
    if kind in FURNITURE_KINDS:
        furniture = object_furniture(obj, loc)
        whole, places = furniture.seat, furniture.seats
    elif kind == "mesh":
        asset = _mesh_asset(obj, loc)
        whole, places = asset.seat(), asset.seats()
    else:
        raise InputError(list(loc) + ["kind"], f"a {kind} has no seat")
    return whole, (tuple(places) if len(places) > 1 else (whole,))


def object_seat(obj: Any, loc: Sequence = (), place: int | None = None,
                place_loc: Sequence | None = None) -> Seat:
    """The world-space seat of a chair / stool / sofa / mesh object, or with `place`
    its seat number `place` of `object_seats` (InputError at `place_loc` when it has
    no such seat; for a box, or a mesh without a usable seat, at the object)."""
    whole, places = _seat_and_places(obj, loc)
    pos, yaw = object_pose(obj)
    if place is None:
        return whole.posed(pos, yaw)
    if not 0 <= place < len(places):
        raise InputError(list(place_loc) if place_loc is not None else list(loc),
                         seat_number_error(str(get(obj, "id", "?")), len(places), place))
    return places[place].posed(pos, yaw)


def object_seats(obj: Any, loc: Sequence = ()) -> list[Seat]:
    """The places one person sits on the object (world space), numbered from the
    sitter's left: a sofa's cushions, a mesh's found cushions; one for a chair or stool."""
    pos, yaw = object_pose(obj)
    return [p.posed(pos, yaw) for p in _seat_and_places(obj, loc)[1]]


def seat_number_problems(scene: Any, instructions: Sequence[tuple[Sequence, Any]]) -> list[InputError]:
    """Every sit action's `seat` that its object does not have, at the action's
    field; `instructions` as (loc, instruction) pairs. Unknown objects and meshes
    without a seat are left to the checks that report them."""
    objects = {get(o, "id"): (i, o) for i, o in enumerate(get(scene, "objects") or [])}
    problems = []
    for loc, instruction in instructions:
        for j, act in enumerate(get(instruction, "actions") or []):
            place = get(act, "seat")
            if get(act, "do") != "sit" or place is None or get(act, "object") not in objects:
                continue
            i, obj = objects[get(act, "object")]
            try:
                count = len(object_seats(obj, ["scene", "objects", i]))
            except InputError:
                continue
            if place >= count:
                problems.append(InputError(list(loc) + ["actions", j, "seat"],
                                           seat_number_error(str(get(obj, "id")), count, place)))
    return problems


def seats_report(scene: Any) -> dict[str, list[dict]]:
    """The seats of every object one can sit on, by object id, numbered from the
    sitter's left (validation answers them; a sit action's `seat` picks one).
    Meshes whose seat is not found are left out (their report says why)."""
    out = {}
    for i, obj in enumerate(get(scene, "objects") or []):
        if get(obj, "kind") not in FURNITURE_KINDS + ("mesh",):
            continue
        try:
            seats = object_seats(obj, ["scene", "objects", i])
        except InputError:
            continue
        out[str(get(obj, "id"))] = [{"seat": n, **seat.report()} for n, seat in enumerate(seats)]
    return out


__all__ = ["FURNITURE_KINDS", "Obstacle", "get", "object_pose", "object_furniture", "object_footprints",
           "hull_band_polygon", "scene_obstacles", "object_seat", "object_seats", "seat_number_problems",
           "seats_report"]
