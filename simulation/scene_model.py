"""A scene (services.schemas.Scene) as one MuJoCo model: the character plus every
object as static world geoms.

Furniture parts become box/cylinder primitives, boxes one box, user meshes one
mesh geom per convex hull of their decomposition (simulation.meshes). All object geoms
use friction 1 and condim 3, like the character, and are named
`obj:<object id>:<part>` so contacts and penetrations can be attributed to objects.
Object geoms sit directly in the worldbody, so MuJoCo body ids stay humanoid index + 1.

Per object a `SceneObjectInfo` records the world pose, the 8 world bounding-box
corners, the floor footprint (for blocked-path checks) and, for seatable objects, the
world seat record with the sit target 5 cm above the seat-top centre and the
records of its places (a sofa's cushions; a mesh's as simulation.meshes finds them).

Built models are cached in-process by the content hash of the scene's objects (the
character's start does not change the model), so a batch of jobs on one scene builds
it once. `SceneModel` is shared between jobs: treat it as read-only and make one
`MjData` per job (`make_data()`).
"""
from __future__ import annotations

import hashlib
import math
import threading
from collections import OrderedDict
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any, Sequence

import numpy as np

from simulation import furniture as F
from simulation import humanoid as H
from services.errors import InputError

OBJECT_FRICTION = "1 0.005 0.0001"
OBJECT_CONDIM = 3
GEOM_PREFIX = "obj:"
COLORS = {
    "chair": "0.58 0.40 0.24 1",
    "stool": "0.50 0.36 0.26 1",
    "sofa": "0.36 0.44 0.56 1",
    "box": "0.62 0.58 0.46 1",
    "mesh": "0.60 0.56 0.52 1",
}
FOOTPRINT_MAX_HEIGHT = 1.8  # geometry above this never blocks a walking character
CACHE_SIZE = 16


# ---------------------------------------------------------------------------
# Records
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class SeatRecord:
    """A seat in world coordinates. `center` is the seat-top centre; a seated person
    faces `facing_yaw` (radians); `sit_target` is the sit policy's root target."""

    center: np.ndarray  # (3,)
    facing_yaw: float
    sit_target: np.ndarray  # (3,)
    front_center: np.ndarray  # (2,) middle of the seat's front edge
    width: float
    depth: float
    height: float
    seat: F.Seat  # the same seat as simulation.furniture's record, posed in the world

    @property
    def facing(self) -> np.ndarray:
        return np.array([math.cos(self.facing_yaw), math.sin(self.facing_yaw)])


@dataclass(frozen=True)
class SceneObjectInfo:
    id: str
    kind: str
    index: int  # position in scene.objects
    position: np.ndarray  # (3,) the pose position (base centre / mesh origin)
    yaw: float  # radians
    bbox_corners: np.ndarray  # (8, 3) world, x fastest then y then z (bottom four first)
    footprint: np.ndarray  # (N, 2) counter-clockwise convex floor polygon, world
    geom_ids: tuple[int, ...]
    seat: SeatRecord | None = None  # the whole seat (a sofa's middle)
    seat_error: InputError | None = None  # a mesh whose seat could not be found
    seats: tuple[SeatRecord, ...] = ()  # the places one person sits, from the sitter's left
    goal_pos: np.ndarray | None = None  # (3,) the object position the interaction goal uses
    goal_yaw: float = 0.0  # the object yaw the interaction goal uses (the seat's facing)

    @property
    def seatable(self) -> bool:
        return self.kind in ("chair", "stool", "sofa", "mesh")

    def require_seat(self, loc: Sequence | None = None, place: int | None = None) -> SeatRecord:
        """The seat (or its place `place`, one of `seats`), or the InputError explaining
        why the object has none."""
        if self.seat is not None:
            if place is None:
                return self.seat
            if not 0 <= place < len(self.seats):
                raise InputError(list(loc) if loc is not None else ["scene", "objects", self.index],
                                 F.seat_number_error(self.id, len(self.seats), place))
            return self.seats[place]
        if self.seat_error is not None:
            raise self.seat_error
        raise InputError(list(loc) if loc is not None else ["scene", "objects", self.index],
                         f"object {self.id!r} is a {self.kind}; it has no seat")


@dataclass
class SceneModel:
    model: Any  # mujoco.MjModel, shared: read-only
    xml: str
    content_hash: str
    objects: dict[str, SceneObjectInfo]  # in scene order
    floor_geom: int
    geom_object: np.ndarray  # (ngeom,) object index per geom, -1 floor/other world geom, -2 character
    object_ids: tuple[str, ...]
    build_seconds: float = 0.0
    extra: dict = field(default_factory=dict)

    def object(self, object_id: str) -> SceneObjectInfo:
        return self.objects[object_id]

    def make_data(self):
        import mujoco

        return mujoco.MjData(self.model)

    def obstacle_polygons(self) -> list[np.ndarray]:
        return [o.footprint for o in self.objects.values()]

    def geom_name(self, geom_id: int) -> str:
        import mujoco

        return mujoco.mj_id2name(self.model, mujoco.mjtObj.mjOBJ_GEOM, int(geom_id)) or ""


# ---------------------------------------------------------------------------
# Geometry helpers
# ---------------------------------------------------------------------------


def _fmt(v: Sequence[float]) -> str:
    return " ".join(f"{float(x):.9g}" for x in v)


def _yaw_quat(yaw_rad: float) -> tuple[float, float, float, float]:
    return (math.cos(yaw_rad / 2), 0.0, 0.0, math.sin(yaw_rad / 2))


def _pose(points: np.ndarray, position: Sequence[float], yaw_rad: float) -> np.ndarray:
    """Object-frame points (N, 3) into the world: rotate about z, translate."""
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    p = np.asarray(points, dtype=float)
    out = np.empty_like(p)
    out[:, 0] = c * p[:, 0] - s * p[:, 1] + position[0]
    out[:, 1] = s * p[:, 0] + c * p[:, 1] + position[1]
    out[:, 2] = p[:, 2] + position[2]
    return out


def box_corners(lo: Sequence[float], hi: Sequence[float]) -> np.ndarray:
    """The 8 corners of an axis-aligned box, x fastest, then y, then z."""
    return np.array([[(lo, hi)[ix][0], (lo, hi)[iy][1], (lo, hi)[iz][2]]
                     for iz in (0, 1) for iy in (0, 1) for ix in (0, 1)], dtype=float)


def _seat_record(seat_obj: F.Seat, position: Sequence[float], yaw_deg: float) -> SeatRecord:
    w = seat_obj.posed(list(position), yaw_deg)
    c = np.array(w.center, dtype=float)
    return SeatRecord(center=c, facing_yaw=math.radians(w.facing_yaw_deg),
                      sit_target=np.array(w.sit_target(), dtype=float),
                      front_center=np.array(w.front_center, dtype=float),
                      width=float(w.width), depth=float(w.depth), height=float(c[2]), seat=w)


def object_geom_xml(name: str, attrs: dict, kind: str, margin: float | None = None) -> str:
    """The one MJCF writer of an object's static geom (training, serving and the
    reference-motion tools all use it, so their contact settings cannot drift):
    `attrs` as `furniture.Part.mjcf()` gives them (type, size, pos, quat) or a mesh
    geom's (type "mesh", mesh, pos, quat); `margin` > 0 makes MuJoCo report contacts
    that far out (distance queries; never in a simulated scene)."""
    extra = ""
    if "mesh" in attrs:
        extra = f' mesh="{attrs["mesh"]}"'
    size = f' size="{_fmt(attrs["size"])}"' if "size" in attrs else ""
    margin_attr = f' margin="{margin:g}"' if margin else ""
    return (f'    <geom name="{name}" type="{attrs["type"]}"{size}{extra} pos="{_fmt(attrs["pos"])}" '
            f'quat="{_fmt(attrs["quat"])}" condim="{OBJECT_CONDIM}" friction="{OBJECT_FRICTION}"{margin_attr} '
            f'rgba="{COLORS.get(kind, COLORS["mesh"])}"/>')


def furniture_geoms_xml(furn: F.Furniture, object_id: str, position: Sequence[float] = (0.0, 0.0, 0.0),
                        yaw_deg: float = 0.0, margin: float | None = None) -> tuple[list[str], list[str]]:
    """A parametric piece of furniture's parts as static world geoms named
    `obj:<object_id>:<part>`, posed in the world: (geom lines, geom names)."""
    lines, names = [], []
    for part in furn.posed_parts(list(position), yaw_deg):
        name = f"{GEOM_PREFIX}{object_id}:{part.name}"
        lines.append(object_geom_xml(name, part.mjcf(), furn.kind, margin))
        names.append(name)
    return lines, names


def hull_geoms_xml(hulls: Sequence[Any], object_id: str, position: Sequence[float] = (0.0, 0.0, 0.0),
                   yaw_deg: float = 0.0) -> tuple[list[str], list[str], list[str]]:
    """A mesh object's convex hulls (simulation.meshes, object frame) as mesh assets
    `objmesh:<object_id>:<k>` and static world geoms `obj:<object_id>:hull<k>` posed in
    the world: (asset lines, geom lines, geom names). Serving's mesh objects and the
    training envs of mesh pieces (simulation.upholstered) both write them here."""
    assets, lines, names = [], [], []
    quat = _yaw_quat(math.radians(float(yaw_deg)))
    for k, hull in enumerate(hulls):
        v = np.asarray(hull.vertices, dtype=float)
        f = np.asarray(hull.faces, dtype=np.int64)
        mesh_name = f"objmesh:{object_id}:{k}"
        assets.append(f'    <mesh name="{mesh_name}" vertex="{_fmt(v.ravel())}" face="{" ".join(map(str, f.ravel()))}" '
                      f'inertia="convex"/>')
        name = f"{GEOM_PREFIX}{object_id}:hull{k}"
        lines.append(object_geom_xml(name, {"type": "mesh", "mesh": mesh_name, "pos": tuple(position), "quat": quat},
                                     "mesh"))
        names.append(name)
    return assets, lines, names


def _places(places: Sequence[F.Seat], whole: SeatRecord, position, yaw_deg: float) -> tuple[SeatRecord, ...]:
    """World records of an object's seat places; a single place is the whole seat."""
    if len(places) <= 1:
        return (whole,)
    return tuple(_seat_record(place, position, yaw_deg) for place in places)


# ---------------------------------------------------------------------------
# Content hash
# ---------------------------------------------------------------------------


@lru_cache(maxsize=1)
def _humanoid_digest() -> bytes:
    """The character's MJCF, hashed once per process (it only changes with the code)."""
    return hashlib.sha256(H.humanoid_mjcf().encode()).digest()


def scene_content_hash(scene) -> str:
    """Hash of what the MuJoCo model depends on: the objects (kinds, poses, dims,
    mesh data or the identity of a mesh file). The character's start is left out."""
    h = hashlib.sha256(b"interscene-scene-model-v2\n")
    h.update(_humanoid_digest())
    for obj in scene.objects:
        # pydantic's own JSON: fields in model order, so the same object gives the same
        # bytes (and it is several times faster than dumping and sorting a dict: this
        # runs for every job, a cache hit included)
        h.update(obj.model_dump_json().encode())
        h.update(b"\n")
        path = getattr(getattr(obj, "mesh", None), "path", None)
        if obj.kind == "mesh" and path is not None:
            try:
                from simulation.meshes import resolve_mesh_path

                st = Path(resolve_mesh_path(path)).stat()
                h.update(f"|{st.st_size}|{st.st_mtime_ns}".encode())
            except Exception:  # the build reports a bad path with its loc
                h.update(b"|missing")
    return h.hexdigest()


# ---------------------------------------------------------------------------
# Building
# ---------------------------------------------------------------------------


@dataclass
class _Pending:
    """What the builder collects for one object before the model compiles."""

    id: str
    kind: str
    index: int
    position: np.ndarray
    yaw: float
    bbox: np.ndarray
    footprint: np.ndarray
    geom_names: list[str]
    seat: SeatRecord | None = None
    seat_error: InputError | None = None
    seats: tuple[SeatRecord, ...] = ()
    goal_pos: np.ndarray | None = None
    goal_yaw: float = 0.0


def _furniture(obj, i: int, loc: list, xml: list[str]) -> _Pending:
    dims = F.dims_from_spec(obj.kind, obj.dims, loc=loc + ["dims"])
    furn = F.build_furniture(obj.kind, dims)
    pos = np.array(obj.pose.position, dtype=float)
    yaw_deg = float(obj.pose.yaw_deg)
    yaw = math.radians(yaw_deg)
    lines, names = furniture_geoms_xml(furn, obj.id, pos, yaw_deg)
    xml.extend(lines)
    seat = _seat_record(furn.seat, pos, yaw_deg)
    seats = _places(furn.seats, seat, pos, yaw_deg)
    low = [p for p in furn.parts if p.z_range[0] + pos[2] < FOOTPRINT_MAX_HEIGHT]
    fp_local = F.convex_hull_2d(np.concatenate([p.footprint() for p in (low or furn.parts)]))
    fp = _pose(np.column_stack([fp_local, np.zeros(len(fp_local))]), pos, yaw)[:, :2]
    return _Pending(obj.id, obj.kind, i, pos, yaw, _pose(furn.bounding_box_corners(), pos, yaw), fp, names,
                    seat=seat, seats=seats, goal_pos=pos.copy(), goal_yaw=seat.facing_yaw)


def _box(obj, i: int, xml: list[str]) -> _Pending:
    pos = np.array(obj.pose.position, dtype=float)
    yaw = math.radians(float(obj.pose.yaw_deg))
    sx, sy, sz = (float(v) for v in obj.size)
    name = f"{GEOM_PREFIX}{obj.id}:box"
    xml.append(object_geom_xml(name, {"type": "box", "size": (sx / 2, sy / 2, sz / 2),
                                "pos": (pos[0], pos[1], pos[2] + sz / 2), "quat": _yaw_quat(yaw)}, "box"))
    corners = _pose(box_corners((-sx / 2, -sy / 2, 0.0), (sx / 2, sy / 2, sz)), pos, yaw)
    fp = corners[[0, 1, 3, 2], :2]  # counter-clockwise
    return _Pending(obj.id, "box", i, pos, yaw, corners, fp, [name], goal_pos=pos.copy(), goal_yaw=yaw)


def _mesh(obj, i: int, loc: list, xml: list[str], assets: list[str]) -> _Pending:
    from simulation import meshes as M

    asset = M.load_mesh_object(obj, loc)
    pos = np.array(obj.pose.position, dtype=float)
    yaw_deg = float(obj.pose.yaw_deg)
    yaw = math.radians(yaw_deg)
    hulls = asset.hulls()
    mesh_lines, geom_lines, names = hull_geoms_xml(hulls, obj.id, pos, yaw_deg)
    assets.extend(mesh_lines)
    xml.extend(geom_lines)
    all_pts = [np.asarray(h.vertices, dtype=float) for h in hulls]
    low_pts = [v for v in all_pts if v[:, 2].min() + pos[2] < FOOTPRINT_MAX_HEIGHT]
    if not names:
        raise InputError(loc + ["mesh"], "the mesh produced no collision geometry")
    lo, hi = asset.mesh.bounds
    corners = _pose(box_corners(lo, hi), pos, yaw)
    pts = np.concatenate(low_pts or all_pts)
    fp_local = F.convex_hull_2d(pts[:, :2])
    fp = _pose(np.column_stack([fp_local, np.zeros(len(fp_local))]), pos, yaw)[:, :2]
    seat = err = None
    seats: tuple[SeatRecord, ...] = ()
    try:
        seat = _seat_record(asset.seat(), pos, yaw_deg)
        seats = _places(asset.seats(), seat, pos, yaw_deg)
    except InputError as exc:
        err = exc
    if seat is not None:
        goal_pos = np.array([seat.center[0], seat.center[1], corners[:, 2].min()])
        goal_yaw = seat.facing_yaw
    else:
        goal_pos = np.array([corners[:, 0].mean(), corners[:, 1].mean(), corners[:, 2].min()])
        goal_yaw = yaw
    return _Pending(obj.id, "mesh", i, pos, yaw, corners, fp, names, seat=seat, seat_error=err, seats=seats,
                    goal_pos=goal_pos, goal_yaw=goal_yaw)


def _compile(scene, loc_prefix: Sequence = ("scene",)) -> SceneModel:
    import time

    import mujoco

    t0 = time.perf_counter()
    xml_geoms: list[str] = []
    xml_assets: list[str] = []
    pending: list[_Pending] = []
    for i, obj in enumerate(scene.objects):
        loc = list(loc_prefix) + ["objects", i]
        if obj.kind in F.KINDS:
            try:
                pending.append(_furniture(obj, i, loc, xml_geoms))
            except ValueError as exc:  # build_furniture's own limits
                raise InputError(loc + ["dims"], str(exc)) from None
        elif obj.kind == "box":
            pending.append(_box(obj, i, xml_geoms))
        elif obj.kind == "mesh":
            pending.append(_mesh(obj, i, loc, xml_geoms, xml_assets))
        else:  # the schema forbids it; keep the message readable anyway
            raise InputError(loc + ["kind"], f"unknown object kind {obj.kind!r}")
    xml = H.humanoid_mjcf(worldbody_extra="\n".join(xml_geoms), asset_extra="\n".join(xml_assets),
                          model_name="interscene_scene")
    try:
        model = mujoco.MjModel.from_xml_string(xml)
    except ValueError as exc:
        raise InputError(list(loc_prefix) + ["objects"], f"the scene does not compile in MuJoCo: {exc}") from None
    ngeom = model.ngeom
    geom_object = np.full(ngeom, -1, dtype=np.int64)
    geom_object[model.geom_bodyid > 0] = -2
    objects: dict[str, SceneObjectInfo] = {}
    for p in pending:
        ids = tuple(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, n) for n in p.geom_names)
        geom_object[list(ids)] = p.index
        objects[p.id] = SceneObjectInfo(
            id=p.id, kind=p.kind, index=p.index, position=p.position, yaw=p.yaw, bbox_corners=p.bbox,
            footprint=p.footprint, geom_ids=ids, seat=p.seat, seat_error=p.seat_error,
            seats=p.seats or ((p.seat,) if p.seat is not None else ()), goal_pos=p.goal_pos, goal_yaw=p.goal_yaw)
    floor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, "floor")
    return SceneModel(model=model, xml=xml, content_hash="", objects=objects, floor_geom=int(floor),
                      geom_object=geom_object, object_ids=tuple(o.id for o in scene.objects),
                      build_seconds=time.perf_counter() - t0)


_CACHE: "OrderedDict[str, SceneModel]" = OrderedDict()
_LOCK = threading.Lock()
_STATS = {"hits": 0, "misses": 0}


def build_scene_model(scene, *, use_cache: bool = True, loc_prefix: Sequence = ("scene",)) -> SceneModel:
    """The scene's MuJoCo model and object records (cached by content hash).

    Raises InputError (loc under `loc_prefix`) for objects that cannot be built:
    bad furniture dimensions, unreadable meshes, a scene MuJoCo rejects."""
    key = scene_content_hash(scene)
    if use_cache:
        with _LOCK:
            hit = _CACHE.get(key)
            if hit is not None:
                _CACHE.move_to_end(key)
                _STATS["hits"] += 1
                return hit
    sm = _compile(scene, loc_prefix)
    sm.content_hash = key
    if use_cache:
        with _LOCK:
            _STATS["misses"] += 1
            _CACHE[key] = sm
            while len(_CACHE) > CACHE_SIZE:
                _CACHE.popitem(last=False)
    return sm


def cache_info() -> dict:
    with _LOCK:
        return {"size": len(_CACHE), "max": CACHE_SIZE, **_STATS}


def clear_cache() -> None:
    with _LOCK:
        _CACHE.clear()
        _STATS["hits"] = _STATS["misses"] = 0


def point_polygon_distance(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Signed distance (negative inside) from 2D points (M, 2) to a counter-clockwise
    convex polygon (N, 2)."""
    p = np.asarray(points, dtype=float)[:, None, :]
    a = poly[None, :, :]
    b = np.roll(poly, -1, axis=0)[None, :, :]
    ab = b - a
    t = np.clip(((p - a) * ab).sum(-1) / np.maximum((ab * ab).sum(-1), 1e-18), 0.0, 1.0)
    closest = a + t[..., None] * ab
    d = np.linalg.norm(p - closest, axis=-1).min(axis=1)
    cross = ab[..., 0] * (p[..., 1] - a[..., 1]) - ab[..., 1] * (p[..., 0] - a[..., 0])
    inside = (cross >= 0).all(axis=1)
    return np.where(inside, -d, d)


__all__ = [
    "SeatRecord", "SceneObjectInfo", "SceneModel", "build_scene_model", "scene_content_hash",
    "cache_info", "clear_cache", "box_corners", "point_polygon_distance", "GEOM_PREFIX", "hull_geoms_xml",
]
