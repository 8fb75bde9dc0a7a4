"""User meshes: loading with limits, placement, seat detection and convex collision hulls.

A scene object of kind "mesh" names its geometry either by `{"path": ...}` (a
relative path under the mesh root: `INTERSCENE_MESH_ROOT`, else the settings'
`mesh_dir` / `INTERSCENE_MESH_DIR`, default ./data/meshes) or by
`{"data": <base64>, "format": "obj"|"glb"|"stl"}`. Vertices are read as metres in
the object frame: OBJ and STL z up (`up_axis` "y" turns a y-up file), GLB +y up as
glTF defines; both are turned to +z up, (x, y, z) -> (x, -z, y), then multiplied by
`scale`. Only geometry is read: materials and textures (mtllib, usemtl, images in
a GLB) are skipped, so a missing .mtl or texture never fails a load.

Limits are checked before heavy work: the file / decoded size
(`INTERSCENE_MESH_MAX_BYTES`, default 20 MB) before parsing, the face count from the
file header or text where the format allows and again after parsing
(`INTERSCENE_MESH_MAX_FACES`, default 200,000). Degenerate meshes (no faces,
NaN/inf vertices, flat or zero volume, absurdly large) are rejected, and so is a
mesh taller than MAX_OBJECT_HEIGHT, with the length unit it was likely drawn in.
Every such problem is an `InputError` whose loc names the field.

Placement: the object's pose puts the mesh origin at pose.position, so the floor
is at z = -pose z in the mesh's frame. A mesh reaching more than FLOOR_TOLERANCE
below the floor is refused unless the object says `"ground": true`, which moves
the mesh (and a given seat) so its lowest vertex is on the floor.

Seats are searched relative to the floor (`find_seat_layout`: the whole seat and
every place on it, one per cushion of a sofa, each facing its own way on an
L-shaped one), and a seat is only accepted where the sit policy works
(`seat_problem`: heights from simulation.furniture.SUPPORTED_SEAT_HEIGHTS; a backless
top deeper and wider than any trained seat is a table). Results are memoised
in-process by mesh content and placement.

Collision geometry is a list of convex hulls: connected pieces that are already
convex become their own hull; the others go through CoACD. Results are cached on
disk (`INTERSCENE_CACHE_DIR`, default ./data/cache) keyed by a hash of the mesh
content and the parameters, and, in workers, in the result store's shared area
(`use_shared_hull_store`), so one mesh is decomposed once across all hosts.
"""
from __future__ import annotations

import base64
import binascii
import hashlib
import io
import json
import math
import os
import re
import struct
import threading
from collections import OrderedDict
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import trimesh
from scipy import ndimage

from simulation import furniture as F
from services.errors import InputError
from simulation.furniture import Seat

FORMATS = ("obj", "glb", "stl")
DEFAULT_MAX_BYTES = 20 * 1024 * 1024
DEFAULT_MAX_FACES = 200_000
MAX_EXTENT = 20.0  # metres, after scale
MIN_EXTENT = 1e-3
MIN_HULL_VOLUME = 1e-6  # m^3 (1 cm^3)
UP_AXES = ("z", "y")

# Units: nothing in a room stands taller than this (wardrobes ~2.4 m, ceilings
# 2.4-3 m), so a taller mesh was drawn in smaller units than metres; the likely
# unit is the one that brings its height nearest a chair's.
MAX_OBJECT_HEIGHT = 3.5  # metres, after scale
CHAIR_HEIGHTS = (0.4, 1.2)  # a chair's overall height, metres
LENGTH_UNITS = (("decimetres", 0.1), ("centimetres", 0.01), ("millimetres", 0.001))

FLOOR_TOLERANCE = 0.01  # a mesh may reach this far below the floor (modelling slack)

# Seat search
SEAT_BAND = (0.30, 0.80)  # seat-top heights searched, metres above the floor (wider than the
#                           trained heights, so a surface just outside them is named, not missed)
SEAT_HEIGHT_TOL = 0.005  # a seat this close outside the trained heights still passes (rounding)
# Table rule: a backless, armless top deeper than any trained seat (plus the height
# field's measuring slack) and wider than a one-person seat is a table, not a seat.
TABLE_MIN_DEPTH = F.TRAINED_SEAT_DEPTH_MAX + 0.05
TABLE_MIN_WIDTH = F.TRAINED_SINGLE_SEAT_WIDTH_MAX
SEAT_MIN_SIZE = 0.28  # diameter of the largest circle that must fit on the seat
SEAT_FLAT_TOL = 0.025  # +- height variation allowed within one seat surface
SEAT_HEADROOM = 0.30  # free height above a seat surface (an overhang higher than this is fine)
BACK_MIN_RISE = 0.12  # geometry this far above the seat counts as back/arms
BACK_SEARCH_RADIUS = 0.8
# Seats of several places (find_seat_layout): read in the mesh's own square axes when
# its vertical faces agree on them this well (0: no agreement, 1: a box).
AXES_MIN_COHERENCE = 0.3
SIDE_STRIP = 0.30  # metres beyond a cushion's edge looked at to tell its front from its back and sides
LEG_ROOM_DROP = 0.08  # in front of a place the surface lies this far below the seat, or is the floor
PLACE_MAX_DEPTH = 0.9  # a cushion deeper than this along its facing is for lying on (a chaise)
RUN_FRONT_TOL = 0.08  # places whose front edges line up within this, facing one way, are one run

# CoACD, kept modest so a chair decomposes in seconds
# ("preprocess_mode" "auto" here means: off for a watertight piece, on otherwise.)
# Measured on a merged (single-piece) chair with arms: 3 s, 13 hulls, hull volume
# 1.16x the chair's; a torus: 1 s, 7 hulls.
COACD_PARAMS: dict[str, Any] = dict(
    threshold=0.1, max_convex_hull=16, preprocess_mode="auto", preprocess_resolution=40,
    resolution=500, mcts_nodes=10, mcts_iterations=30, mcts_max_depth=2,
    merge=True, max_ch_vertex=64, seed=0,
)
MAX_PIECES_SEPARATE = 32  # more connected pieces than this: decompose the mesh as a whole
CACHE_VERSION = 1


# ---------------------------------------------------------------------------
# Configuration
# ---------------------------------------------------------------------------


def _env_int(name: str, default: int) -> int:
    v = os.environ.get(name, "").strip()
    return int(v) if v else default


def mesh_root() -> Path:
    v = os.environ.get("INTERSCENE_MESH_ROOT", "").strip()
    if v:
        return Path(v)
    try:
        from services.config import get_settings

        return Path(get_settings().mesh_dir)
    except Exception:  # pragma: no cover - config is part of the project
        return Path("./data/meshes")


def cache_dir() -> Path:
    v = os.environ.get("INTERSCENE_CACHE_DIR", "").strip()
    return Path(v) if v else Path("./data/cache")


def max_bytes() -> int:
    return _env_int("INTERSCENE_MESH_MAX_BYTES", DEFAULT_MAX_BYTES)


def max_faces() -> int:
    return _env_int("INTERSCENE_MESH_MAX_FACES", DEFAULT_MAX_FACES)


def _mb(n: int) -> str:
    return f"{n / 1e6:.1f} MB"


# ---------------------------------------------------------------------------
# Reading the source
# ---------------------------------------------------------------------------


def _get(obj: Any, name: str, default: Any = None) -> Any:
    if obj is None:
        return default
    if isinstance(obj, dict):
        return obj.get(name, default)
    return getattr(obj, name, default)


def resolve_mesh_path(path: str, root: str | os.PathLike | None = None,
                      loc: Sequence = ("mesh", "path")) -> Path:
    """The file a relative `path` names under the mesh root. Rejects absolute
    paths, drive letters, '..', NUL bytes and symlinks that lead outside the root."""
    loc = list(loc)
    if not isinstance(path, str) or not path.strip():
        raise InputError(loc, "must be a non-empty relative path")
    if "\x00" in path:
        raise InputError(loc, "must not contain NUL characters")
    norm = path.replace("\\", "/")
    if norm.startswith("/") or re.match(r"^[A-Za-z]:", norm) or norm.startswith("~"):
        raise InputError(loc, "must be a relative path under the server's mesh directory")
    if any(p == ".." for p in norm.split("/")):
        raise InputError(loc, "must not contain '..'")
    base = Path(root) if root is not None else mesh_root()
    base_real = base.resolve()
    target = (base_real / norm).resolve()
    try:
        target.relative_to(base_real)
    except ValueError:
        raise InputError(loc, "points outside the server's mesh directory") from None
    if not target.is_file():
        raise InputError(loc, f"no mesh file {path!r} in the server's mesh directory")
    return target


def _read_source(spec: Any, loc: list, root: Any) -> tuple[bytes, str, list]:
    """(file bytes, format, loc of the field that supplied them)."""
    limit = max_bytes()
    path = _get(spec, "path")
    data = _get(spec, "data")
    if path is not None and data is not None:
        raise InputError(loc, 'give either "path" or "data", not both')
    if path is not None:
        ploc = loc + ["path"]
        target = resolve_mesh_path(path, root, ploc)
        fmt = target.suffix.lower().lstrip(".")
        if fmt not in FORMATS:
            raise InputError(ploc, f"unsupported mesh file type {target.suffix!r}; use .obj, .glb or .stl")
        size = target.stat().st_size
        if size > limit:
            raise InputError(ploc, f"mesh file is {_mb(size)}; the limit is {_mb(limit)}")
        return target.read_bytes(), fmt, ploc
    if data is None:
        raise InputError(loc, 'needs "path" or "data"')
    dloc = loc + ["data"]
    fmt = _get(spec, "format")
    if fmt not in FORMATS:
        raise InputError(loc + ["format"], f"must be one of {', '.join(FORMATS)}")
    if not isinstance(data, (str, bytes)):
        raise InputError(dloc, "must be a base64 string")
    if isinstance(data, str):
        data = data.encode("ascii", errors="replace")
    # Check the size before decoding: 4 base64 characters carry 3 bytes.
    if len(data) > (limit + 2) // 3 * 4 + 1024:
        raise InputError(dloc, f"encoded mesh is {_mb(len(data))}; the decoded limit is {_mb(limit)}")
    data = re.sub(rb"\s+", b"", data)
    try:
        raw = base64.b64decode(data, validate=True)
    except (binascii.Error, ValueError):
        raise InputError(dloc, "is not valid base64") from None
    if len(raw) > limit:
        raise InputError(dloc, f"decoded mesh is {_mb(len(raw))}; the limit is {_mb(limit)}")
    return raw, fmt, dloc


def _quick_face_count(raw: bytes, fmt: str) -> int | None:
    """Face count read cheaply from the file before parsing (None: unknown)."""
    try:
        if fmt == "stl":
            if len(raw) >= 84:
                n = struct.unpack_from("<I", raw, 80)[0]
                if 84 + 50 * n == len(raw):
                    return n
            return raw.count(b"facet") if raw.lstrip()[:5].lower() == b"solid" else None
        if fmt == "obj":
            # a polygon line gives at least one triangle
            return raw.count(b"\nf ") + raw.count(b"\nf\t") + int(raw.startswith(b"f "))
        if fmt == "glb":
            magic, _version, _length = struct.unpack_from("<4sII", raw, 0)
            if magic != b"glTF":
                return None
            clen, ctype = struct.unpack_from("<I4s", raw, 12)
            if ctype != b"JSON":
                return None
            doc = json.loads(raw[20:20 + clen])
            acc = doc.get("accessors", [])
            total = 0
            for m in doc.get("meshes", []):
                for prim in m.get("primitives", []):
                    idx = prim.get("indices")
                    if idx is not None:
                        total += int(acc[idx].get("count", 0)) // 3
                    else:
                        pos = prim.get("attributes", {}).get("POSITION")
                        if pos is not None:
                            total += int(acc[pos].get("count", 0)) // 3
            return total
    except Exception:
        return None
    return None


Y_UP_TO_Z_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])  # (x, y, z) -> (x, -z, y)
GLTF_TO_Z_UP = Y_UP_TO_Z_UP  # glTF is +y up


def _parse(raw: bytes, fmt: str, sloc: list, up_axis: str = "z") -> trimesh.Trimesh:
    try:
        # Geometry only: materials would need the .mtl and textures beside the file
        # (an embedded OBJ has none) and a GLB's images would be decoded for nothing.
        loaded = trimesh.load(io.BytesIO(raw), file_type=fmt, force="mesh", process=False, skip_materials=True)
    except Exception as exc:  # trimesh raises many types on bad files
        raise InputError(sloc, f"could not read the {fmt} file: {type(exc).__name__}: {exc}"[:300]) from None
    if isinstance(loaded, trimesh.Scene):  # an empty scene
        loaded = loaded.to_mesh() if len(loaded.geometry) else trimesh.Trimesh()
    if not isinstance(loaded, trimesh.Trimesh):
        raise InputError(sloc, f"the {fmt} file holds no triangle mesh")
    if (fmt == "glb" or up_axis == "y") and len(loaded.vertices):
        v = np.asarray(loaded.vertices, dtype=float)
        loaded = trimesh.Trimesh(vertices=v @ Y_UP_TO_Z_UP.T, faces=loaded.faces, process=False)
    return loaded


def _scale_vector(scale: Any, loc: list) -> np.ndarray:
    if scale is None:
        return np.ones(3)
    if isinstance(scale, (int, float)) and not isinstance(scale, bool):
        s = np.full(3, float(scale))
    else:
        try:
            s = np.asarray(scale, dtype=float).reshape(-1)
        except (TypeError, ValueError):
            raise InputError(loc, "must be a number or [sx, sy, sz]") from None
        if s.shape != (3,):
            raise InputError(loc, "must be a number or [sx, sy, sz]")
    if not np.all(np.isfinite(s)) or np.any(s <= 0):
        raise InputError(loc, "must be positive and finite")
    return s


def likely_unit(height: float) -> tuple[str, float]:
    """(name, metres per unit) of the length unit that brings a too-tall mesh's
    `height` (read as metres) nearest a chair's height (log distance)."""
    lo, hi = CHAIR_HEIGHTS

    def off(h: float) -> float:
        return max(math.log(lo / h), math.log(h / hi), 0.0) if h > 0 else math.inf

    return min(LENGTH_UNITS, key=lambda u: off(height * u[1]))


def _check_units(ext: np.ndarray, s: np.ndarray, sloc: list) -> None:
    """A mesh taller than anything in a room was drawn in mm, cm or dm: say which."""
    height = float(ext[2])
    if height <= MAX_OBJECT_HEIGHT:
        return
    unit, factor = likely_unit(height)
    fixed = s * factor
    suggest = f"{fixed[0]:g}" if np.allclose(fixed, fixed[0]) else "[" + ", ".join(f"{v:g}" for v in fixed) + "]"
    raise InputError(sloc, f"the mesh is {height:.4g} units tall ({ext.max():.4g} m across read as metres, after "
                           f"scale): likely {unit}; set scale {suggest} (nothing in a room is over "
                           f"{MAX_OBJECT_HEIGHT:g} m tall, a chair is {CHAIR_HEIGHTS[0]:g}-{CHAIR_HEIGHTS[1]:g} m)")


def load_mesh(spec: Any, scale: Any = None, *, loc: Sequence = ("mesh",),
              scale_loc: Sequence | None = None, root: Any = None, up_axis: str = "z",
              up_axis_loc: Sequence | None = None) -> trimesh.Trimesh:
    """Load, check and scale a mesh given as {"path": ...} or {"data", "format"}
    (a dict or the schema's model), turned z-up (`up_axis` "y": an OBJ/STL drawn
    y-up; GLB is always y-up). `loc` is the location of the mesh field."""
    loc = list(loc)
    if up_axis not in UP_AXES:
        raise InputError(list(up_axis_loc) if up_axis_loc is not None else loc[:-1] + ["up_axis"],
                         f"must be one of {', '.join(UP_AXES)}")
    raw, fmt, sloc = _read_source(spec, loc, root)
    fmax = max_faces()
    n = _quick_face_count(raw, fmt)
    if n is not None and n > fmax:
        raise InputError(sloc, f"mesh has {n} faces; the limit is {fmax}")
    mesh = _parse(raw, fmt, sloc, up_axis)
    v = np.asarray(mesh.vertices, dtype=float)
    f = np.asarray(mesh.faces)
    if len(f) == 0 or len(v) == 0:
        raise InputError(sloc, "mesh has no faces")
    if len(f) > fmax:
        raise InputError(sloc, f"mesh has {len(f)} faces; the limit is {fmax}")
    if not np.all(np.isfinite(v)):
        raise InputError(sloc, "mesh has NaN or infinite vertex coordinates")
    if f.min() < 0 or f.max() >= len(v):
        raise InputError(sloc, "mesh faces index missing vertices")
    s = _scale_vector(scale, list(scale_loc) if scale_loc is not None else loc[:-1] + ["scale"])
    mesh = trimesh.Trimesh(vertices=v * s, faces=f, process=True)
    mesh.update_faces(mesh.nondegenerate_faces())
    mesh.remove_unreferenced_vertices()
    if len(mesh.faces) == 0:
        raise InputError(sloc, "mesh has only degenerate (zero-area) faces")
    ext = mesh.extents
    _check_units(ext, s, sloc)
    if float(ext.max()) > MAX_EXTENT:
        raise InputError(sloc, f"mesh is {ext.max():.1f} m across after scale; the limit is {MAX_EXTENT:g} m "
                               f"(are the units right? vertices are read as metres)")
    if float(ext.min()) < MIN_EXTENT:
        axis = "xyz"[int(np.argmin(ext))]
        raise InputError(sloc, f"mesh is flat (extent {ext.min():.2g} m along {axis}); it needs a volume")
    if not _has_volume(np.asarray(mesh.vertices)):
        raise InputError(sloc, "mesh has zero volume")
    return mesh


def _hull_volume(points: np.ndarray) -> float:
    try:
        return float(trimesh.convex.convex_hull(points).volume)
    except Exception:
        return 0.0


def _has_volume(vertices: np.ndarray, sample: int = 4096) -> bool:
    """Whether the convex hull of the vertices has a volume. The hull of a sample
    (with the extreme points) holds no more than the whole one, so it settles the
    common case: qhull over 100k near-degenerate points (a finely divided cylinder)
    takes tens of seconds."""
    if len(vertices) > sample:
        pick = np.unique(np.r_[np.linspace(0, len(vertices) - 1, sample).astype(np.int64),
                               vertices.argmin(axis=0), vertices.argmax(axis=0)])
        if _hull_volume(vertices[pick]) > MIN_HULL_VOLUME:
            return True
    return _hull_volume(vertices) > MIN_HULL_VOLUME


def content_hash(mesh: trimesh.Trimesh) -> str:
    h = hashlib.sha256()
    h.update(np.ascontiguousarray(mesh.vertices, dtype="<f8").tobytes())
    h.update(np.ascontiguousarray(mesh.faces, dtype="<i8").tobytes())
    return h.hexdigest()


# ---------------------------------------------------------------------------
# Seat detection
# ---------------------------------------------------------------------------


@dataclass
class HeightField:
    """Downward ray casts over the mesh: per grid cell the seat-candidate height
    (an upward surface with headroom, NaN where none) and the top-most hit."""

    origin: np.ndarray  # xy of cell (0, 0)
    spacing: float
    seat_z: np.ndarray  # (nx, ny)
    top_z: np.ndarray  # (nx, ny)

    def xy(self, i: np.ndarray, j: np.ndarray) -> np.ndarray:
        return np.stack([self.origin[0] + i * self.spacing, self.origin[1] + j * self.spacing], axis=-1)


def height_field(mesh: trimesh.Trimesh, band: tuple[float, float] = SEAT_BAND,
                 spacing: float = 0.02, max_rays: int = 20_000) -> HeightField:
    lo, hi = mesh.bounds
    size = hi[:2] - lo[:2]
    spacing = max(spacing, math.sqrt(float(size[0] * size[1]) / max_rays))
    nx = max(1, int(math.floor(size[0] / spacing)) + 1)
    ny = max(1, int(math.floor(size[1] / spacing)) + 1)
    origin = lo[:2] + (size - spacing * np.array([nx - 1, ny - 1])) / 2
    ii, jj = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
    xy = np.stack([origin[0] + ii.ravel() * spacing, origin[1] + jj.ravel() * spacing], axis=1)
    z0 = hi[2] + 0.1
    origins = np.column_stack([xy, np.full(len(xy), z0)])
    dirs = np.tile([0.0, 0.0, -1.0], (len(xy), 1))
    locs, ray_idx, tri_idx = mesh.ray.intersects_location(origins, dirs, multiple_hits=True)
    seat = np.full(len(xy), np.nan)
    top = np.full(len(xy), np.nan)
    if len(locs):
        z = locs[:, 2]
        nz = np.abs(mesh.face_normals[tri_idx, 2])
        order = np.lexsort((-z, ray_idx))  # by ray, top-most first
        r, z, nz = ray_idx[order], z[order], nz[order]
        first = np.r_[True, r[1:] != r[:-1]]
        top[r[first]] = z[first]
        above = np.r_[np.inf, z[:-1]]
        above[first] = np.inf
        ok = (nz > 0.9) & (z >= band[0] - SEAT_FLAT_TOL) & (z <= band[1] + SEAT_FLAT_TOL) \
            & (above - z >= SEAT_HEADROOM)
        # highest qualifying hit per ray (rows are sorted top-most first)
        rr, zz = r[ok], z[ok]
        keep = np.r_[True, rr[1:] != rr[:-1]] if len(rr) else np.zeros(0, bool)
        seat[rr[keep]] = zz[keep]
    return HeightField(origin, spacing, seat.reshape(nx, ny), top.reshape(nx, ny))


def _snap_yaw(yaw: float, tol: float = 8.0) -> float:
    k = round(yaw / 90.0)
    return 90.0 * k if abs(yaw - 90.0 * k) <= tol else yaw


def _seat_extents(hf: HeightField, mask: np.ndarray, center: np.ndarray, yaw: float):
    i, j = np.nonzero(mask)
    p = hf.xy(i, j) - center
    f = np.array([math.cos(math.radians(yaw)), math.sin(math.radians(yaw))])
    l = np.array([-f[1], f[0]])
    a, b = p @ f, p @ l
    h = hf.spacing / 2
    return float(a.max() - a.min() + 2 * h), float(b.max() - b.min() + 2 * h), float(a.max() + h)


def _tall_geometry_offset(hf: HeightField, center: np.ndarray, seat_h: float) -> np.ndarray | None:
    """Mean offset from the seat centre of the geometry rising BACK_MIN_RISE above the
    seat within BACK_SEARCH_RADIUS (a back, arms); None when there is none."""
    i, j = np.nonzero(np.isfinite(hf.top_z) & (hf.top_z > seat_h + BACK_MIN_RISE))
    if len(i) == 0:
        return None
    p = hf.xy(i, j) - center
    near = np.linalg.norm(p, axis=1) <= BACK_SEARCH_RADIUS
    if not np.any(near):
        return None
    return p[near].mean(axis=0)


def _facing_from_back(offset: np.ndarray | None) -> float:
    """Yaw facing away from the tall geometry around the seat (`_tall_geometry_offset`);
    +x when there is none or it is balanced (arms on both sides)."""
    if offset is None or np.linalg.norm(offset) < 0.05:
        return 0.0
    return _snap_yaw(math.degrees(math.atan2(-offset[1], -offset[0])))


def _flat_patches(hf: HeightField, band: tuple[float, float], min_size: float) -> list[tuple[np.ndarray, np.ndarray]]:
    """(cells, distance to the nearest outside cell) of every flat, upward patch with
    headroom whose top lies in `band` (mesh frame) and that fits a `min_size`
    circle, largest first. Patches 0.02 m apart in height overlap: one surface
    may come several times."""
    H = hf.seat_z
    valid = np.isfinite(H)
    out: list[tuple[int, np.ndarray, np.ndarray]] = []
    if not np.any(valid):
        return []
    need = (min_size / 2) / hf.spacing + 0.5  # in cells, distance to the nearest outside cell
    Hv = np.where(valid, H, -10.0)
    for level in np.arange(band[0], band[1] + 1e-9, 0.02):
        mask = valid & (np.abs(Hv - level) <= SEAT_FLAT_TOL)
        if mask.sum() < 4:
            continue
        labels, n = ndimage.label(mask, structure=np.ones((3, 3)))
        # one distance transform per level: 8-separated patches see each other's
        # cells only past an outside cell, so it is each patch's own distance
        dist = ndimage.distance_transform_edt(np.pad(mask, 1))[1:-1, 1:-1]
        index = np.arange(1, n + 1)
        widest = ndimage.maximum(dist, labels, index)
        areas = ndimage.sum(mask, labels, index)
        for k, wide, area in zip(index, widest, areas):
            if wide >= need:
                comp = labels == k
                out.append((int(area), comp, np.where(comp, dist, 0.0)))
    out.sort(key=lambda t: -t[0])
    return [(comp, dist) for _, comp, dist in out]


def _seat_on_patch(hf: HeightField, comp: np.ndarray, dist: np.ndarray) -> tuple[Seat, bool]:
    """The seat a patch makes (centre on the ridge of its distance map, facing away
    from the backrest) and whether a back or arms rise beside it."""
    seat_h = float(np.median(hf.seat_z[comp]))
    ridge = dist >= dist.max() - 1.0
    ri, rj = np.nonzero(ridge)
    pts = hf.xy(ri, rj)
    c = pts.mean(axis=0)
    c = pts[int(np.argmin(np.linalg.norm(pts - c, axis=1)))] if not _in_mask(hf, comp, c) else c
    tall = _tall_geometry_offset(hf, c, seat_h)
    yaw = _facing_from_back(tall)
    depth, width, front = _seat_extents(hf, comp, c, yaw)
    seat = Seat(center=(float(c[0]), float(c[1]), seat_h), facing_yaw_deg=yaw, height=seat_h,
                depth=depth, width=width, front_offset=front)
    return seat, tall is not None


def seat_problem(seat: Seat, floor_z: float = 0.0, *, backed: bool | None = None) -> str | None:
    """Why the sit policy cannot use `seat` (None: it can). `floor_z` is the floor's
    height in the seat's frame; `backed` whether a back or arms rise beside the seat
    (None for a seat the user gave: the table rule is for detected seats only)."""
    h = seat.height - floor_z
    if backed is False and seat.depth > TABLE_MIN_DEPTH and seat.width > TABLE_MIN_WIDTH:
        return (f"looks like a table: a flat top {seat.depth:.2f} m deep and {seat.width:.2f} m wide at "
                f"{h:.2f} m with no back or arms; no seat the sit policy was trained on is deeper than "
                f"{F.TRAINED_SEAT_DEPTH_MAX:.2f} m, nor one person's seat wider than "
                f"{F.TRAINED_SINGLE_SEAT_WIDTH_MAX:.2f} m (give \"seat\" explicitly to sit on it anyway)")
    lo, hi = F.SUPPORTED_SEAT_HEIGHTS
    if not lo - SEAT_HEIGHT_TOL <= h <= hi + SEAT_HEIGHT_TOL:
        return (f"the seat is {h:.2f} m above the floor; the sit and get-up policies work on seats "
                f"{lo:.2f}-{hi:.2f} m high (check the scale, pose z and up_axis)")
    return None


@dataclass(frozen=True)
class SeatLayout:
    """What a mesh offers to sit on: `seat`, the whole seat (a sofa's main run, as
    simulation.furniture's sofa seat), and `places`, one per person, numbered from
    the sitter's left (and, over several runs, from one end of the chain to the other)."""

    seat: Seat
    places: tuple[Seat, ...]


def find_seat(mesh: trimesh.Trimesh, loc: Sequence = ("seat",), *, floor_z: float = 0.0,
              band: tuple[float, float] = SEAT_BAND, min_size: float = SEAT_MIN_SIZE) -> Seat:
    """The whole seat of a mesh (`find_seat_layout`)."""
    return find_seat_layout(mesh, loc, floor_z=floor_z, band=band, min_size=min_size).seat


def find_seat_layout(mesh: trimesh.Trimesh, loc: Sequence = ("seat",), *, floor_z: float = 0.0,
                     band: tuple[float, float] = SEAT_BAND, min_size: float = SEAT_MIN_SIZE) -> SeatLayout:
    """The seats of a mesh in its own frame, where the floor is at z = `floor_z`.

    The seat height is that of the largest flat, upward patch with headroom whose
    top lies `band` above the floor, that fits a `min_size` circle and that the sit
    policy can use (`seat_problem`). Every cushion at that height is then a
    candidate place, read in the mesh's own square axes (`mesh_axes`: sofas are
    built square, so one cushion's shape cannot skew the facing): its front is the
    side with room for the legs, its back the side with a backrest rising behind
    (`_place_facing`). A corner cushion (no room in front) and a chaise (deeper than
    PLACE_MAX_DEPTH) are no places; a cushion wide enough for two or more is split
    (simulation.furniture.seat_positions: a place per 0.6 m). Places facing one way with their fronts
    in line are a run; the whole seat spans the run with the most places. A mesh
    without square axes, or without a place found so, has the largest patch as its
    whole seat, facing away from the tall geometry around it, split into places.

    Raises InputError at `loc` when there is no seat: why the largest patch was
    refused, or that none was found."""
    mesh_band = (floor_z + band[0], floor_z + band[1])
    axes_yaw, coherence = mesh_axes(mesh)
    square = coherence >= AXES_MIN_COHERENCE
    turn = -axes_yaw if square and abs(axes_yaw) > 1e-9 else 0.0
    level = mesh if not turn else mesh.copy().apply_transform(
        trimesh.transformations.rotation_matrix(math.radians(turn), [0.0, 0.0, 1.0]))
    hf = height_field(level, mesh_band)
    refused = None
    for comp, dist in _flat_patches(hf, mesh_band, min_size):
        seat, backed = _seat_on_patch(hf, comp, dist)
        why = seat_problem(seat, floor_z, backed=backed)
        if why is None:
            break
        refused = refused or why
    else:
        if refused is not None:
            raise InputError(list(loc), refused)
        raise InputError(list(loc), "no seat surface found: no flat, upward-facing area of at least "
                                    f"{min_size:.2f} m across with its top {band[0]:.2f}-{band[1]:.2f} m "
                                    f"above the floor (the floor is at z = {floor_z:.2f} m in the mesh's frame: "
                                    "-pose z; OBJ/STL are read z-up unless up_axis is \"y\", GLB y-up as glTF "
                                    "defines); give \"seat\" explicitly")
    runs = _runs(hf, seat.height, min_size) if square else []
    if runs:
        # the most places, then the widest, then facing nearest the mesh's own +x
        main = max(runs, key=lambda run: (len(run), round(sum(p.width for p in run), 2),
                                          -abs(F.wrap_deg(run[0].facing_yaw_deg - turn))))
        layout = SeatLayout(_whole_run_seat(main), tuple(p for run in runs for p in run))
    else:
        layout = SeatLayout(seat, F.seat_positions(seat))
    if not turn:
        return layout
    return SeatLayout(layout.seat.posed((0.0, 0.0, 0.0), -turn),
                      tuple(p.posed((0.0, 0.0, 0.0), -turn) for p in layout.places))


def mesh_axes(mesh: trimesh.Trimesh) -> tuple[float, float]:
    """(yaw in degrees within (-45, 45], coherence 0-1) of the mesh's square
    horizontal axes: the mean direction of its faces' horizontal normals on the
    circle of 4x the angle (so the four sides of a box agree), weighted by area."""
    n = np.asarray(mesh.face_normals, dtype=float)
    w = np.asarray(mesh.area_faces, dtype=float) * np.hypot(n[:, 0], n[:, 1])
    total = float(w.sum())
    if total <= 0:
        return 0.0, 0.0
    c = np.sum(w * np.exp(4j * np.arctan2(n[:, 1], n[:, 0]))) / total
    return math.degrees(np.angle(c) / 4.0), float(abs(c))


_SIDES = ((1, 0), (0, 1), (-1, 0), (0, -1))  # +x, +y, -x, -y
_SIDE_YAWS = (0.0, 90.0, 180.0, -90.0)


def _side_strip(hf: HeightField, box: tuple[int, int, int, int], side: tuple[int, int]) -> np.ndarray:
    """top_z of the cells just beyond one side of a cell box (i0, i1, j0, j1), SIDE_STRIP
    deep, over the middle 70 % of that side: (columns along the side, cells outward);
    NaN where nothing is (the floor, or past the grid)."""
    i0, i1, j0, j1 = box
    deep = max(2, int(round(SIDE_STRIP / hf.spacing)))
    a0, a1 = (j0, j1) if side[0] else (i0, i1)
    trim = int(round(0.15 * (a1 - a0)))
    along = np.arange(a0 + trim, a1 - trim + 1)
    out = np.arange(1, deep + 1)
    if side[0]:
        ii = (i1 + out if side[0] > 0 else i0 - out)[None, :].repeat(len(along), 0)
        jj = along[:, None].repeat(deep, 1)
    else:
        jj = (j1 + out if side[1] > 0 else j0 - out)[None, :].repeat(len(along), 0)
        ii = along[:, None].repeat(deep, 1)
    inside = (ii >= 0) & (ii < hf.top_z.shape[0]) & (jj >= 0) & (jj < hf.top_z.shape[1])
    top = np.full(ii.shape, np.nan)
    top[inside] = hf.top_z[ii[inside], jj[inside]]
    return top


def _place_facing(hf: HeightField, box: tuple[int, int, int, int], seat_h: float) -> tuple[int, bool]:
    """(index into _SIDES of the way a person sits on the cushion in `box`, whether
    there is room for the legs that way). Per side: the share of its columns that
    meet a backrest or arm (geometry BACK_MIN_RISE above the seat) within SIDE_STRIP,
    and the share that are open (mostly floor or LEG_ROOM_DROP below the seat, and
    nothing tall). A person faces an open side with something tall behind; between
    sides equally good, across the cushion's shorter extent, then the first side."""
    tall, open_ = [], []
    for side in _SIDES:
        top = _side_strip(hf, box, side)
        high = np.nan_to_num(top, nan=-np.inf) > seat_h + BACK_MIN_RISE
        low = ~(np.nan_to_num(top, nan=-np.inf) >= seat_h - LEG_ROOM_DROP)
        tall.append(float(high.any(axis=1).mean()) if len(top) else 0.0)
        open_.append(float(((low.mean(axis=1) >= 0.7) & ~high.any(axis=1)).mean()) if len(top) else 1.0)
    i0, i1, j0, j1 = box
    shorter = 0 if (i1 - i0) <= (j1 - j0) else 1  # facing across x (sides 0, 2) or across y (1, 3)
    score = [round(open_[k] + tall[(k + 2) % 4], 2) for k in range(4)]
    best = max(range(4), key=lambda k: (score[k], k % 2 == shorter, -k))
    return best, open_[best] >= 0.5


def _runs(hf: HeightField, seat_h: float, min_size: float) -> list[list[Seat]]:
    """The places on the cushions at `seat_h` (see find_seat_layout), grouped in runs,
    each run from its sitter's left, the runs chained end to end."""
    H = hf.seat_z
    mask = np.isfinite(H) & (np.abs(np.where(np.isfinite(H), H, -10.0) - seat_h) <= SEAT_FLAT_TOL)
    labels, n = ndimage.label(mask, structure=np.ones((3, 3)))
    dist = ndimage.distance_transform_edt(np.pad(mask, 1))[1:-1, 1:-1]
    need = (min_size / 2) / hf.spacing + 0.5
    places: list[tuple[int, Seat]] = []
    for k in range(1, n + 1):
        comp = labels == k
        if dist[comp].max() < need:
            continue
        ii, jj = np.nonzero(comp)
        box = (int(ii.min()), int(ii.max()), int(jj.min()), int(jj.max()))
        if comp.sum() < 0.75 * (box[1] - box[0] + 1) * (box[3] - box[2] + 1):
            continue  # not a cushion's rectangle (an L of cushions merged into one surface)
        side, room = _place_facing(hf, box, seat_h)
        if not room:
            continue  # a corner cushion: nowhere for the legs
        lo = hf.xy(np.array(box[0]), np.array(box[2])) - hf.spacing / 2
        hi = hf.xy(np.array(box[1]), np.array(box[3])) + hf.spacing / 2
        depth, width = (hi - lo) if side % 2 == 0 else (hi - lo)[::-1]
        if depth > PLACE_MAX_DEPTH:
            continue  # a chaise
        c = (lo + hi) / 2
        top = float(np.median(H[comp]))
        seat = Seat(center=(float(c[0]), float(c[1]), top), facing_yaw_deg=_SIDE_YAWS[side], height=top,
                    depth=float(depth), width=float(width), front_offset=float(depth / 2))
        places += [(side, p) for p in F.seat_positions(seat)]  # a bench cushion seats several
    runs: list[list[Seat]] = []
    for side in range(4):
        f = np.array(_SIDES[side], dtype=float)
        left = np.array([-f[1], f[0]])
        mine: list[list[Seat]] = []
        for p in sorted((p for s, p in places if s == side), key=lambda p: float(np.dot(p.front_center, f))):
            run = next((r for r in mine if abs(np.dot(np.subtract(r[0].front_center, p.front_center), f))
                        <= RUN_FRONT_TOL), None)  # fronts in line: one run
            if run is None:
                mine.append([p])
            else:
                run.append(p)
        runs += [sorted(r, key=lambda p: -float(np.dot(p.center[:2], left))) for r in mine]
    return _chained(runs)


def _chained(runs: list[list[Seat]]) -> list[list[Seat]]:
    """Runs in the order that walks from one end of the seating to the other (the
    shortest total step from each run's last place to the next run's first)."""
    if len(runs) <= 1 or len(runs) > 5:
        return runs
    from itertools import permutations

    def step(a: list[Seat], b: list[Seat]) -> float:
        return float(np.hypot(a[-1].center[0] - b[0].center[0], a[-1].center[1] - b[0].center[1]))

    best = min(permutations(range(len(runs))), key=lambda order: (
        sum(step(runs[a], runs[b]) for a, b in zip(order, order[1:])), order))
    return [runs[k] for k in best]


def _whole_run_seat(run: list[Seat]) -> Seat:
    """The seat spanning a run's places (all facing one way)."""
    if len(run) == 1:
        return run[0]
    f = np.array(run[0].facing)
    left = np.array([-f[1], f[0]])
    along = [float(np.dot(p.center[:2], left)) for p in run]
    lo = min(a - p.width / 2 for a, p in zip(along, run))
    hi = max(a + p.width / 2 for a, p in zip(along, run))
    depth = max(p.depth for p in run)
    front = max(float(np.dot(p.front_center, f)) for p in run)
    c = (lo + hi) / 2 * left + (front - depth / 2) * f
    return replace(run[0], center=(float(c[0]), float(c[1]), float(np.mean([p.center[2] for p in run]))),
                   width=float(hi - lo), depth=float(depth), front_offset=float(depth / 2))


def _in_mask(hf: HeightField, mask: np.ndarray, p: np.ndarray) -> bool:
    i = int(round((p[0] - hf.origin[0]) / hf.spacing))
    j = int(round((p[1] - hf.origin[1]) / hf.spacing))
    return 0 <= i < mask.shape[0] and 0 <= j < mask.shape[1] and bool(mask[i, j])


def seat_from_spec(mesh: trimesh.Trimesh, spec: Any, loc: Sequence = ("seat",)) -> Seat:
    """A seat the user gave ({"position": [x, y, z], "facing_yaw_deg": a}, object
    frame after scale). Its extents come from the flat patch under the point
    when there is one, else a 0.40 m square."""
    loc = list(loc)
    try:
        p = np.asarray(_get(spec, "position"), dtype=float).reshape(3)
    except (TypeError, ValueError):
        raise InputError(loc + ["position"], "must be [x, y, z]") from None
    yaw = float(_get(spec, "facing_yaw_deg", 0.0) or 0.0)
    if not np.all(np.isfinite(p)) or not math.isfinite(yaw):
        raise InputError(loc, "must be finite numbers")
    lo, hi = mesh.bounds
    if np.any(p[:2] < lo[:2] - 0.1) or np.any(p[:2] > hi[:2] + 0.1) or p[2] < lo[2] - 0.1 or p[2] > hi[2] + 0.2:
        raise InputError(loc + ["position"], "seat point lies outside the mesh's bounds (object coordinates, "
                                             "after scale)")
    depth = width = 0.40
    front = 0.20
    band = (max(0.0, p[2] - 0.1), p[2] + 0.1)
    hf = height_field(mesh, band)
    H = hf.seat_z
    mask = np.isfinite(H) & (np.abs(np.where(np.isfinite(H), H, -10.0) - p[2]) <= 2 * SEAT_FLAT_TOL)
    labels, _ = ndimage.label(mask, structure=np.ones((3, 3)))
    i = int(round((p[0] - hf.origin[0]) / hf.spacing))
    j = int(round((p[1] - hf.origin[1]) / hf.spacing))
    if 0 <= i < mask.shape[0] and 0 <= j < mask.shape[1] and labels[i, j] > 0:
        depth, width, front = _seat_extents(hf, labels == labels[i, j], p[:2], yaw)
    return Seat(center=(float(p[0]), float(p[1]), float(p[2])), facing_yaw_deg=yaw, height=float(p[2]),
                depth=depth, width=width, front_offset=front)


# ---------------------------------------------------------------------------
# Convex decomposition with a disk cache
# ---------------------------------------------------------------------------


def _is_convex_piece(piece: trimesh.Trimesh, hull: trimesh.Trimesh, tol: float = 0.02) -> bool:
    if not piece.is_watertight:
        return False
    vol = abs(float(piece.volume))
    return vol > 0 and float(hull.volume) - vol <= tol * float(hull.volume)


def _hull(vertices: np.ndarray) -> trimesh.Trimesh | None:
    try:
        h = trimesh.convex.convex_hull(np.asarray(vertices, dtype=float))
    except Exception:
        return None
    if len(h.faces) < 4 or not float(h.volume) > 1e-9:
        return None
    return h


def _run_coacd(mesh: trimesh.Trimesh, params: dict) -> list[trimesh.Trimesh]:
    import coacd

    coacd.set_log_level("error")
    p = dict(params)
    if p.get("preprocess_mode") == "auto":
        p["preprocess_mode"] = "off" if mesh.is_watertight else "on"
    parts = coacd.run_coacd(coacd.Mesh(np.asarray(mesh.vertices, dtype=float),
                                       np.asarray(mesh.faces, dtype=np.int64)), **p)
    out = []
    for verts, _faces in parts:
        h = _hull(verts)
        if h is not None:
            out.append(h)
    return out


def _decompose(mesh: trimesh.Trimesh, params: dict) -> list[trimesh.Trimesh]:
    pieces = mesh.split(only_watertight=False)
    if len(pieces) == 0:
        pieces = [mesh]
    hulls: list[trimesh.Trimesh] = []
    if len(pieces) > MAX_PIECES_SEPARATE:
        whole = _hull(mesh.vertices)
        if whole is not None and _is_convex_piece(mesh, whole):
            return [whole]
        return _run_coacd(mesh, params)
    for piece in pieces:
        if float(piece.extents.max()) < 0.01:
            continue  # crumbs: nothing to collide with
        h = _hull(piece.vertices)
        if h is None:
            continue  # flat piece (a single sheet): no volume to collide with
        if _is_convex_piece(piece, h):
            hulls.append(h)
        else:
            hulls.extend(_run_coacd(piece, params))
    if not hulls:
        whole = _hull(mesh.vertices)
        if whole is not None:
            hulls.append(whole)
    return hulls


def _cache_key(mesh: trimesh.Trimesh, params: dict) -> str:
    try:
        from importlib.metadata import version

        cv = version("coacd")
    except Exception:
        cv = "?"
    h = hashlib.sha256()
    h.update(json.dumps({"v": CACHE_VERSION, "coacd": cv, "params": params,
                         "pieces": MAX_PIECES_SEPARATE}, sort_keys=True).encode())
    h.update(content_hash(mesh).encode())
    return h.hexdigest()


def _save_hulls(path: Path, hulls: list[trimesh.Trimesh]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.{threading.get_ident()}.tmp")
    verts = [np.asarray(h.vertices, dtype=float) for h in hulls]
    faces = [np.asarray(h.faces, dtype=np.int64) for h in hulls]
    with open(tmp, "wb") as fh:
        np.savez(fh, vertices=np.concatenate(verts) if verts else np.zeros((0, 3)),
                 faces=np.concatenate(faces) if faces else np.zeros((0, 3), np.int64),
                 nv=np.array([len(v) for v in verts], np.int64), nf=np.array([len(f) for f in faces], np.int64))
    os.replace(tmp, path)


def _load_hulls(path: Path) -> list[trimesh.Trimesh] | None:
    try:
        with np.load(path) as z:
            v, f, nv, nf = z["vertices"], z["faces"], z["nv"], z["nf"]
    except Exception:
        return None
    out = []
    vo = fo = 0
    for a, b in zip(nv, nf):
        out.append(trimesh.Trimesh(vertices=v[vo:vo + a], faces=f[fo:fo + b], process=False))
        vo += int(a)
        fo += int(b)
    return out


# A store every worker reaches (the result store: services.storage), where the
# hulls of each mesh are kept by content hash beside the per-host disk cache, so a
# mesh decomposed on one host is not decomposed again on another. The worker sets
# it at start-up (use_shared_hull_store); None: the disk cache alone.
_shared_hull_store: Any = None


def use_shared_hull_store(store: Any) -> None:
    """Share decomposed hulls through `store` (get_shared / put_shared), or stop (None)."""
    global _shared_hull_store
    _shared_hull_store = store


def _shared_hulls(path: Path) -> list[trimesh.Trimesh] | None:
    """The hulls of cache entry `path` from the shared store, written to `path` too."""
    store = _shared_hull_store
    if store is None:
        return None
    try:
        data = store.get_shared(f"hulls/{path.name}")
    except Exception:  # the store is away: decompose here, as without one
        return None
    if not data:
        return None
    tmp = path.with_name(f".{path.name}.{os.getpid()}.{threading.get_ident()}.shared")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp.write_bytes(data)
        os.replace(tmp, path)
    except OSError:
        return None
    return _load_hulls(path)


def _share_hulls(path: Path) -> None:
    store = _shared_hull_store
    if store is None:
        return
    try:
        store.put_shared(f"hulls/{path.name}", path.read_bytes())
    except Exception:  # best effort: another host decomposes it again
        pass


def convex_hulls(mesh: trimesh.Trimesh, *, params: dict | None = None,
                 cache: str | os.PathLike | None | bool = None) -> list[trimesh.Trimesh]:
    """Convex collision pieces of `mesh` (same frame). A convex mesh gives its own
    hull; otherwise connected pieces are taken one by one (convex ones as they
    are, the rest through CoACD). `cache`: a directory, None for the default
    (`INTERSCENE_CACHE_DIR`), False for no caching."""
    p = dict(COACD_PARAMS)
    if params:
        p.update(params)
    path = None
    if cache is not False:
        root = Path(cache) if cache not in (None, True) else cache_dir()
        path = root / "hulls" / f"{_cache_key(mesh, p)}.npz"
        if path.is_file():
            got = _load_hulls(path)
            if got:
                return got
    if path is None:
        return _decompose(mesh, p)
    # Workers of one host share the cache: the first to miss decomposes under an
    # exclusive lock on the entry, the others wait for it and read its result.
    with _EntryLock(path):
        if path.is_file():
            got = _load_hulls(path)
            if got:
                return got
        got = _shared_hulls(path)
        if got:
            return got
        hulls = _decompose(mesh, p)
        if hulls:
            try:
                _save_hulls(path, hulls)
                _share_hulls(path)
            except OSError:
                pass  # a read-only cache only costs time
    return hulls


def cached_hull_count(mesh: trimesh.Trimesh, *, params: dict | None = None) -> int | None:
    """The hull count of `mesh` from the disk cache (None: not decomposed yet)."""
    p = dict(COACD_PARAMS)
    if params:
        p.update(params)
    path = cache_dir() / "hulls" / f"{_cache_key(mesh, p)}.npz"
    try:
        with np.load(path) as z:
            return int(len(z["nv"]))
    except Exception:  # missing or unreadable: unknown
        return None


class _EntryLock:
    """An advisory cross-process lock (flock) on `<entry>.lock`; a no-op where the
    cache folder cannot be written or flock is missing."""

    def __init__(self, path: Path):
        self.path = path.with_name(path.name + ".lock")
        self.fd: int | None = None

    def __enter__(self) -> "_EntryLock":
        try:
            import fcntl

            self.path.parent.mkdir(parents=True, exist_ok=True)
            self.fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
            fcntl.flock(self.fd, fcntl.LOCK_EX)
        except (OSError, ImportError):
            if self.fd is not None:
                os.close(self.fd)
            self.fd = None
        return self

    def __exit__(self, *exc) -> None:
        if self.fd is not None:
            os.close(self.fd)  # closing releases the lock
            self.fd = None


# ---------------------------------------------------------------------------
# A scene's mesh object, all together
# ---------------------------------------------------------------------------


_MOVED_MAX = 4  # grounded placements kept per loaded mesh


@dataclass
class _Loaded:
    mesh: trimesh.Trimesh
    content_hash: str
    hulls: list | None = None
    moved: dict = field(default_factory=dict)  # z shift -> (mesh, hulls or None), for "ground": true

    def at(self, dz: float, cache: Any = None, *, with_hulls: bool = False) -> tuple[trimesh.Trimesh, list | None]:
        """The mesh (and its hulls) moved up by `dz`; the shared originals when 0.
        The hulls are decomposed once, unmoved, so a move does not redo CoACD."""
        if with_hulls and self.hulls is None:
            self.hulls = convex_hulls(self.mesh, cache=cache)
        if not dz:
            return self.mesh, self.hulls
        mesh, hulls = self.moved.get(dz, (None, None))
        if mesh is None:
            mesh = self.mesh.copy()
            mesh.apply_translation([0.0, 0.0, dz])
        if hulls is None and self.hulls is not None:
            hulls = [trimesh.Trimesh(vertices=np.asarray(h.vertices) + [0.0, 0.0, dz], faces=h.faces, process=False)
                     for h in self.hulls]
        if dz not in self.moved and len(self.moved) >= _MOVED_MAX:
            self.moved.pop(next(iter(self.moved)))  # the oldest placement
        self.moved[dz] = (mesh, hulls)
        return mesh, hulls


@dataclass
class MeshAsset:
    """A loaded mesh object in its own (scaled, z-up) frame as placed: `mesh`,
    `hulls()` (convex collision pieces, computed once and cached), `seat()`, and
    `floor_z`, the floor's height in that frame (-pose z). With `"ground": true`
    the mesh, its hulls and a given seat are moved up by `z_shift` so that the
    lowest vertex is on the floor."""

    loaded: _Loaded
    seat_spec: Any = None
    loc: list = field(default_factory=list)
    pose_z: float = 0.0
    z_shift: float = 0.0
    _layout: SeatLayout | None = field(default=None, repr=False)

    @property
    def mesh(self) -> trimesh.Trimesh:
        return self.loaded.at(self.z_shift)[0]

    @property
    def content_hash(self) -> str:
        return self.loaded.content_hash

    @property
    def floor_z(self) -> float:
        return -self.pose_z

    def hulls(self, cache: Any = None) -> list[trimesh.Trimesh]:
        return self.loaded.at(self.z_shift, cache, with_hulls=True)[1]

    def hull_count(self) -> int | None:
        """How many collision hulls the mesh has, where known (decomposed in this
        process or in the disk cache); None before its first decomposition."""
        if self.loaded.hulls is not None:
            return len(self.loaded.hulls)
        return cached_hull_count(self.loaded.mesh)

    def seat(self) -> Seat:
        """The whole seat (object frame, as placed): the user's if given, else found
        (`find_seat_layout`). InputError (under this object's loc) if there is none
        or the sit policy cannot use it (`seat_problem`). Memoised by content and
        placement."""
        return self._seat_layout().seat

    def seats(self) -> tuple[Seat, ...]:
        """The places one person sits (object frame, as placed), from the sitter's
        left: the found cushions, or a given seat split by
        simulation.furniture.seat_positions. InputError as for `seat()`."""
        return self._seat_layout().places

    def _seat_layout(self) -> SeatLayout:
        if self._layout is None:
            spec = json.dumps(self.seat_spec, sort_keys=True, default=str)
            key = (self.content_hash, self.z_shift, self.floor_z, spec)
            with _SEATS_LOCK:
                hit = _SEATS.get(key)
                if hit is not None:
                    _SEATS.move_to_end(key)
            if hit is None:
                try:
                    hit = (self._search_seat(), None, None)
                except InputError as exc:
                    hit = (None, list(exc.loc[len(self.loc):]), exc.msg)  # loc relative to the object
                with _SEATS_LOCK:
                    _SEATS[key] = hit
                    while len(_SEATS) > _SEATS_MAX:
                        _SEATS.popitem(last=False)
            layout, rel_loc, msg = hit
            if layout is None:
                raise InputError(self.loc + rel_loc, msg)
            self._layout = layout
        return self._layout

    def _search_seat(self) -> SeatLayout:
        if self.seat_spec is None:
            return find_seat_layout(self.mesh, self.loc + ["mesh"], floor_z=self.floor_z)
        spec = dict(self.seat_spec)
        if self.z_shift and spec.get("position") is not None:
            p = list(spec["position"])
            spec["position"] = [p[0], p[1], p[2] + self.z_shift] if len(p) == 3 else p
        seat = seat_from_spec(self.mesh, spec, self.loc + ["seat"])
        why = seat_problem(seat, self.floor_z)
        if why is not None:
            raise InputError(self.loc + ["seat", "position"], why)
        return SeatLayout(seat, F.seat_positions(seat))


_LOADED: "OrderedDict[tuple, _Loaded]" = OrderedDict()
_LOADED_LOCK = threading.Lock()
_LOADED_MAX = 16
# Seat searches (ray casts over the mesh) by content hash and placement: the API's
# validation, the scene build and the preview share one.
_SEATS: "OrderedDict[tuple, tuple]" = OrderedDict()
_SEATS_LOCK = threading.Lock()
_SEATS_MAX = 64


def _pose_z(obj: Any, loc: list) -> float:
    position = _get(_get(obj, "pose"), "position")
    if position is None:
        return 0.0
    try:
        z = float(list(position)[2]) if len(position) > 2 else 0.0
    except (TypeError, ValueError):
        raise InputError(loc + ["pose", "position"], "must be [x, y, z]") from None
    if not math.isfinite(z):
        raise InputError(loc + ["pose", "position"], "must be finite numbers")
    return z


def load_mesh_object(obj: Any, loc: Sequence = (), *, root: Any = None) -> MeshAsset:
    """Load and place a scene object of kind "mesh" (dict or schema model). `loc` is
    the object's location, e.g. ["scene", "objects", 3]. A mesh reaching more than
    FLOOR_TOLERANCE below the floor is an InputError at its pose.position unless
    the object has `"ground": true`. Loads are memoised (by the data's hash, or the
    file's path, size and mtime, the scale and the up axis), so the planner and the
    scene builder share one load and one decomposition."""
    loc = list(loc)
    spec = _get(obj, "mesh")
    if spec is None:
        raise InputError(loc + ["mesh"], "field required")
    if hasattr(spec, "model_dump"):
        spec = spec.model_dump()
    scale = _get(obj, "scale")
    up_axis = _get(obj, "up_axis") or "z"
    ground = _get(obj, "ground", False)
    if not isinstance(ground, bool):
        raise InputError(loc + ["ground"], "must be true or false")
    seat_spec = _get(obj, "seat")
    if seat_spec is not None and hasattr(seat_spec, "model_dump"):
        seat_spec = seat_spec.model_dump()
    pose_z = _pose_z(obj, loc)
    s = tuple(_scale_vector(scale, loc + ["scale"]).tolist())
    key: tuple | None = None
    if _get(spec, "path") is not None:
        try:
            target = resolve_mesh_path(_get(spec, "path"), root, loc + ["mesh", "path"])
            st = target.stat()
            key = ("path", str(target), st.st_size, st.st_mtime_ns, s, up_axis)
        except InputError:
            key = None  # load_mesh reports it
    elif isinstance(_get(spec, "data"), (str, bytes)):
        d = _get(spec, "data")
        d = d.encode("ascii", errors="replace") if isinstance(d, str) else d
        key = ("data", hashlib.sha256(d).hexdigest(), _get(spec, "format"), s, up_axis)
    loaded = None
    if key is not None:
        with _LOADED_LOCK:
            loaded = _LOADED.get(key)
            if loaded is not None:
                _LOADED.move_to_end(key)
    if loaded is None:
        mesh = load_mesh(spec, scale, loc=loc + ["mesh"], scale_loc=loc + ["scale"], root=root, up_axis=up_axis,
                         up_axis_loc=loc + ["up_axis"])
        loaded = _Loaded(mesh=mesh, content_hash=content_hash(mesh))
        if key is not None:
            with _LOADED_LOCK:
                _LOADED[key] = loaded
                while len(_LOADED) > _LOADED_MAX:
                    _LOADED.popitem(last=False)
    lowest = pose_z + float(loaded.mesh.bounds[0][2])  # world z of the lowest vertex
    z_shift = 0.0
    if ground:
        z_shift = -lowest
    elif lowest < -FLOOR_TOLERANCE:
        raise InputError(loc + ["pose", "position"],
                         f"the mesh reaches {-lowest:.3f} m below the floor (its lowest vertex is at z = "
                         f"{lowest:.3f} m after pose and scale; {FLOOR_TOLERANCE * 100:g} cm is allowed): raise "
                         f"pose.position z by {-lowest:.3f} or set \"ground\": true to drop it onto the floor")
    return MeshAsset(loaded=loaded, seat_spec=seat_spec, loc=loc, pose_z=pose_z, z_shift=z_shift)


# ---------------------------------------------------------------------------
# What was detected, and the checks validation runs
# ---------------------------------------------------------------------------


def mesh_object_report(obj_id: str, index: int, *, seat: Seat | None = None, given: bool = False,
                       seat_error: str | None = None, hulls: int | None = None) -> dict:
    """One mesh object's detected facts as the job's metrics, the clip header and
    POST /v1/scenes/validate report them. `seat` is in the world (Seat.posed)."""
    return {
        "id": obj_id, "index": index,
        "seat": None if seat is None else {**seat.report(), "source": "given" if given else "detected"},
        "seat_error": seat_error,
        "hulls": hulls,
    }


def inspect_scene_meshes(scene: Any, instructions: Sequence = (), *, all_seats: bool = False,
                         prefix: Sequence = ("scene",), root: Any = None) -> tuple[list[dict], list[InputError]]:
    """The geometry checks of submit-time validation (the schema cannot do them):
    every mesh object is loaded (parse, limits, units, floor) and the seat of every
    mesh a sit action of `instructions` uses is found or checked (seat rules).
    `all_seats`: look for the other meshes' seats too, for the report only.
    Returns (a mesh_object_report per loaded mesh object, the problems found)."""
    sat_on = {a.object for ins in instructions if ins is not None for a in ins.actions if a.do == "sit"}
    reports: list[dict] = []
    problems: list[InputError] = []
    for i, obj in enumerate(scene.objects):
        if obj.kind != "mesh":
            continue
        loc = list(prefix) + ["objects", i]
        try:
            asset = load_mesh_object(obj, loc, root=root)
        except InputError as exc:
            problems.append(exc)
            continue
        except Exception as exc:  # hostile bytes can break a parser in undeclared ways: still the user's input
            problems.append(InputError(loc + ["mesh"], f"could not read the mesh: {type(exc).__name__}: {exc}"[:300]))
            continue
        seat = seat_error = None
        if obj.id in sat_on or all_seats:
            try:
                seat = asset.seat().posed(list(obj.pose.position), float(obj.pose.yaw_deg))
            except InputError as exc:
                seat_error = exc.msg
                if obj.id in sat_on:
                    problems.append(exc)
            except Exception as exc:
                seat_error = f"could not search the mesh for a seat: {type(exc).__name__}: {exc}"[:300]
                if obj.id in sat_on:
                    problems.append(InputError(loc + ["mesh"], seat_error))
        reports.append(mesh_object_report(obj.id, i, seat=seat, given=obj.seat is not None, seat_error=seat_error,
                                          hulls=asset.hull_count()))
    return reports, problems


__all__ = [
    "FORMATS", "UP_AXES", "COACD_PARAMS", "SEAT_BAND", "MAX_OBJECT_HEIGHT", "FLOOR_TOLERANCE", "MeshAsset",
    "HeightField", "mesh_root", "cache_dir", "max_bytes", "max_faces", "resolve_mesh_path", "load_mesh",
    "content_hash", "likely_unit", "height_field", "find_seat", "find_seat_layout", "SeatLayout", "mesh_axes",
    "seat_problem", "seat_from_spec", "convex_hulls",
    "cached_hull_count", "use_shared_hull_store", "load_mesh_object", "mesh_object_report", "inspect_scene_meshes",
]
