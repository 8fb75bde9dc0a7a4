"""User meshes: loading with limits, seat detection and convex collision hulls.

A scene object of kind "mesh" names its geometry either by `{"path": ...}` (a
relative path under the mesh root: `INTERSCENE_MESH_ROOT`, else the settings'
`mesh_dir` / `INTERSCENE_MESH_DIR`, default ./data/meshes) or by
`{"data": <base64>, "format": "obj"|"glb"|"stl"}`. Vertices are read as metres,
z up, in the object frame, then multiplied by `scale`. GLB files follow the glTF
convention (+y up) and are turned to +z up on loading: (x, y, z) -> (x, -z, y).

Limits are checked before heavy work: the file / decoded size
(`INTERSCENE_MESH_MAX_BYTES`, default 20 MB) before parsing, the face count from the
file header or text where the format allows and again after parsing
(`INTERSCENE_MESH_MAX_FACES`, default 200,000). Degenerate meshes (no faces,
NaN/inf vertices, flat or zero volume, absurdly large) are rejected. Every such
problem is an `InputError` whose loc names the field.

Collision geometry is a list of convex hulls: connected pieces that are already
convex become their own hull; the others go through CoACD. Results are cached on
disk (`INTERSCENE_CACHE_DIR`, default ./data/cache) keyed by a hash of the mesh
content and the parameters, so one mesh is decomposed once.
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
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

import numpy as np
import trimesh
from scipy import ndimage

from services.errors import InputError
from services.furniture import Seat

FORMATS = ("obj", "glb", "stl")
DEFAULT_MAX_BYTES = 20 * 1024 * 1024
DEFAULT_MAX_FACES = 200_000
MAX_EXTENT = 20.0  # metres, after scale
MIN_EXTENT = 1e-3
MIN_HULL_VOLUME = 1e-6  # m^3 (1 cm^3)

# Seat search
SEAT_BAND = (0.30, 0.75)  # seat-top heights considered, metres above the object origin
SEAT_MIN_SIZE = 0.28  # diameter of the largest circle that must fit on the seat
SEAT_FLAT_TOL = 0.025  # +- height variation allowed within one seat surface
SEAT_HEADROOM = 0.30  # free height above a seat surface (an overhang higher than this is fine)
BACK_MIN_RISE = 0.12  # geometry this far above the seat counts as back/arms
BACK_SEARCH_RADIUS = 0.8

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


GLTF_TO_Z_UP = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])  # (x, y, z) -> (x, -z, y)


def _parse(raw: bytes, fmt: str, sloc: list) -> trimesh.Trimesh:
    try:
        loaded = trimesh.load(io.BytesIO(raw), file_type=fmt, force="mesh", process=False)
    except Exception as exc:  # trimesh raises many types on bad files
        raise InputError(sloc, f"could not read the {fmt} file: {type(exc).__name__}: {exc}"[:300]) from None
    if isinstance(loaded, trimesh.Scene):  # an empty scene
        loaded = loaded.to_mesh() if len(loaded.geometry) else trimesh.Trimesh()
    if not isinstance(loaded, trimesh.Trimesh):
        raise InputError(sloc, f"the {fmt} file holds no triangle mesh")
    if fmt == "glb" and len(loaded.vertices):
        v = np.asarray(loaded.vertices, dtype=float)
        loaded = trimesh.Trimesh(vertices=v @ GLTF_TO_Z_UP.T, faces=loaded.faces, process=False)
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


def load_mesh(spec: Any, scale: Any = None, *, loc: Sequence = ("mesh",),
              scale_loc: Sequence | None = None, root: Any = None) -> trimesh.Trimesh:
    """Load, check and scale a mesh given as {"path": ...} or {"data", "format"}
    (a dict or the schema's model). `loc` is the location of the mesh field."""
    loc = list(loc)
    raw, fmt, sloc = _read_source(spec, loc, root)
    fmax = max_faces()
    n = _quick_face_count(raw, fmt)
    if n is not None and n > fmax:
        raise InputError(sloc, f"mesh has {n} faces; the limit is {fmax}")
    mesh = _parse(raw, fmt, sloc)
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
    if float(ext.max()) > MAX_EXTENT:
        raise InputError(sloc, f"mesh is {ext.max():.1f} m across after scale; the limit is {MAX_EXTENT:g} m "
                               f"(are the units right? vertices are read as metres)")
    if float(ext.min()) < MIN_EXTENT:
        axis = "xyz"[int(np.argmin(ext))]
        raise InputError(sloc, f"mesh is flat (extent {ext.min():.2g} m along {axis}); it needs a volume")
    try:
        hull_volume = float(mesh.convex_hull.volume)
    except Exception:
        hull_volume = 0.0
    if not hull_volume > MIN_HULL_VOLUME:
        raise InputError(sloc, "mesh has zero volume")
    return mesh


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


def _facing_from_back(hf: HeightField, center: np.ndarray, seat_h: float) -> float:
    """Yaw facing away from the tall geometry (back, arms) around the seat; +x
    when there is none or it is balanced."""
    i, j = np.nonzero(np.isfinite(hf.top_z) & (hf.top_z > seat_h + BACK_MIN_RISE))
    if len(i) == 0:
        return 0.0
    p = hf.xy(i, j) - center
    near = np.linalg.norm(p, axis=1) <= BACK_SEARCH_RADIUS
    if not np.any(near):
        return 0.0
    m = p[near].mean(axis=0)
    if np.linalg.norm(m) < 0.05:
        return 0.0
    return _snap_yaw(math.degrees(math.atan2(-m[1], -m[0])))


def find_seat(mesh: trimesh.Trimesh, loc: Sequence = ("seat",), *, band: tuple[float, float] = SEAT_BAND,
              min_size: float = SEAT_MIN_SIZE, hf: HeightField | None = None) -> Seat:
    """The seat surface of a mesh in its own frame: the largest flat, upward
    patch with headroom whose top lies in `band` and that fits a `min_size`
    circle; facing away from the backrest. Raises InputError at `loc` if none."""
    hf = hf if hf is not None else height_field(mesh, band)
    H = hf.seat_z
    best = None
    valid = np.isfinite(H)
    if np.any(valid):
        need = (min_size / 2) / hf.spacing + 0.5  # in cells, distance to the nearest outside cell
        for level in np.arange(band[0], band[1] + 1e-9, 0.02):
            mask = valid & (np.abs(np.where(valid, H, -10.0) - level) <= SEAT_FLAT_TOL)
            if mask.sum() < 4:
                continue
            labels, n = ndimage.label(mask, structure=np.ones((3, 3)))
            for k in range(1, n + 1):
                comp = labels == k
                area = int(comp.sum())
                if best is not None and area <= best[0]:
                    continue
                dist = ndimage.distance_transform_edt(np.pad(comp, 1))[1:-1, 1:-1]
                if dist.max() < need:
                    continue
                best = (area, comp, dist)
    if best is None:
        raise InputError(list(loc), "no seat surface found: no flat, upward-facing area of at least "
                                    f"{min_size:.2f} m across with its top {band[0]:.2f}-{band[1]:.2f} m "
                                    "above the object origin (meshes are read z-up, GLB y-up as glTF "
                                    "defines); give \"seat\" explicitly")
    _, comp, dist = best
    seat_h = float(np.median(H[comp]))
    ridge = dist >= dist.max() - 1.0
    ri, rj = np.nonzero(ridge)
    pts = hf.xy(ri, rj)
    c = pts.mean(axis=0)
    c = pts[int(np.argmin(np.linalg.norm(pts - c, axis=1)))] if not _in_mask(hf, comp, c) else c
    yaw = _facing_from_back(hf, c, seat_h)
    depth, width, front = _seat_extents(hf, comp, c, yaw)
    return Seat(center=(float(c[0]), float(c[1]), seat_h), facing_yaw_deg=yaw, height=seat_h,
                depth=depth, width=width, front_offset=front)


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
        hulls = _decompose(mesh, p)
        if hulls:
            try:
                _save_hulls(path, hulls)
            except OSError:
                pass  # a read-only cache only costs time
    return hulls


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


@dataclass
class _Loaded:
    mesh: trimesh.Trimesh
    content_hash: str
    hulls: list | None = None


@dataclass
class MeshAsset:
    """A loaded mesh object in its own (scaled) frame: `mesh`, `hulls()` (convex
    collision pieces, computed once and cached) and `seat()`."""

    loaded: _Loaded
    seat_spec: Any = None
    loc: list = field(default_factory=list)
    _seat: Seat | None = field(default=None, repr=False)

    @property
    def mesh(self) -> trimesh.Trimesh:
        return self.loaded.mesh

    @property
    def content_hash(self) -> str:
        return self.loaded.content_hash

    def hulls(self, cache: Any = None) -> list[trimesh.Trimesh]:
        if self.loaded.hulls is None:
            self.loaded.hulls = convex_hulls(self.loaded.mesh, cache=cache)
        return self.loaded.hulls

    def seat(self) -> Seat:
        """The seat (object frame): the user's if given, else found; InputError if none."""
        if self._seat is None:
            if self.seat_spec is not None:
                self._seat = seat_from_spec(self.mesh, self.seat_spec, self.loc + ["seat"])
            else:
                self._seat = find_seat(self.mesh, self.loc + ["mesh"])
        return self._seat


_LOADED: "OrderedDict[tuple, _Loaded]" = OrderedDict()
_LOADED_LOCK = threading.Lock()
_LOADED_MAX = 16


def load_mesh_object(obj: Any, loc: Sequence = (), *, root: Any = None) -> MeshAsset:
    """Load a scene object of kind "mesh" (dict or schema model). `loc` is the
    object's location, e.g. ["scene", "objects", 3]. Loads are memoised (by the
    data's hash, or the file's path, size and mtime, and the scale), so the
    planner and the scene builder share one load and one decomposition."""
    loc = list(loc)
    spec = _get(obj, "mesh")
    if spec is None:
        raise InputError(loc + ["mesh"], "field required")
    if hasattr(spec, "model_dump"):
        spec = spec.model_dump()
    scale = _get(obj, "scale")
    seat_spec = _get(obj, "seat")
    if seat_spec is not None and hasattr(seat_spec, "model_dump"):
        seat_spec = seat_spec.model_dump()
    s = tuple(_scale_vector(scale, loc + ["scale"]).tolist())
    key: tuple | None = None
    if _get(spec, "path") is not None:
        try:
            target = resolve_mesh_path(_get(spec, "path"), root, loc + ["mesh", "path"])
            st = target.stat()
            key = ("path", str(target), st.st_size, st.st_mtime_ns, s)
        except InputError:
            key = None  # load_mesh reports it
    elif isinstance(_get(spec, "data"), (str, bytes)):
        d = _get(spec, "data")
        d = d.encode("ascii", errors="replace") if isinstance(d, str) else d
        key = ("data", hashlib.sha256(d).hexdigest(), _get(spec, "format"), s)
    loaded = None
    if key is not None:
        with _LOADED_LOCK:
            loaded = _LOADED.get(key)
            if loaded is not None:
                _LOADED.move_to_end(key)
    if loaded is None:
        mesh = load_mesh(spec, scale, loc=loc + ["mesh"], scale_loc=loc + ["scale"], root=root)
        loaded = _Loaded(mesh=mesh, content_hash=content_hash(mesh))
        if key is not None:
            with _LOADED_LOCK:
                _LOADED[key] = loaded
                while len(_LOADED) > _LOADED_MAX:
                    _LOADED.popitem(last=False)
    return MeshAsset(loaded=loaded, seat_spec=seat_spec, loc=loc)


__all__ = [
    "FORMATS", "COACD_PARAMS", "SEAT_BAND", "MeshAsset", "HeightField",
    "mesh_root", "cache_dir", "max_bytes", "max_faces", "resolve_mesh_path", "load_mesh", "content_hash",
    "height_field", "find_seat", "seat_from_spec", "convex_hulls", "load_mesh_object",
]
