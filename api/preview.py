"""The web preview and the endpoints it needs.

    router        # app.include_router(router) in api.app.create_app

Routes:
  GET  /preview, /preview/{asset}   the page (web/dist, built by `npm run build` in
                                    web/; no auth: it is a static shell, all data
                                    comes from the authenticated endpoints below)
  GET  /v1/character                the character's bodies and collision geoms
                                    (simulation.humanoid), for drawing it
  POST /v1/scenes/geometry          a scene's renderable geometry in world
                                    coordinates: furniture as the box/cylinder parts
                                    the simulation uses, boxes, meshes as triangles
  GET  /v1/examples                 the example scenes + instructions (examples/)
  GET  /v1/jobs/{id}/events         Server-Sent Events: the job's status/progress
                                    until it finishes

Auth: the /v1 routes take the same API keys as the rest of the API (Bearer header).
EventSource cannot set headers, so the events stream also accepts the key as a
cookie `interscene_key` (what the page sets, Path=/v1/jobs, SameSite=Strict) or a
`?key=` query parameter; all are compared in constant time and never logged (a
filter on uvicorn's access log masks `key=` in logged request lines).

Coordinates everywhere are the simulation's: metres, z up, yaw about +z in degrees,
quaternions (w, x, y, z).

Events stream tuning (environment, read per request):
  INTERSCENE_SSE_POLL_S       how often the job record is read (default 0.25 s)
  INTERSCENE_SSE_HEARTBEAT_S  comment line after this long without an event (15 s)
  INTERSCENE_SSE_MAX_S        the stream ends after this long; EventSource reconnects
                              by itself (default 300 s)
  INTERSCENE_WEB_DIR          the built page (default <repo>/web/dist)
  INTERSCENE_EXAMPLES_DIR     the examples (default <repo>/examples)
"""
from __future__ import annotations

import asyncio
import json
import logging
import math
import mimetypes
import os
import re
import time
from functools import lru_cache
from pathlib import Path
from typing import Any, AsyncIterator
from urllib.parse import unquote

import numpy as np
import redis
from fastapi import APIRouter, Depends, HTTPException, Query, Request, Response
from fastapi.responses import FileResponse, JSONResponse, StreamingResponse
from starlette.concurrency import run_in_threadpool

from api.auth import check_key, require_api_key
from api.service import JOB_ID_RE, decode_json_body
from services.queue import record_from_hash

log = logging.getLogger("interscene.preview")

REPO = Path(__file__).resolve().parents[1]
COOKIE_NAME = "interscene_key"
QUERY_KEY = "key"

router = APIRouter()
_authed = APIRouter(prefix="/v1", dependencies=[Depends(require_api_key)])
_events = APIRouter(prefix="/v1")

_JSON = "application/json"


def _dumps(obj: Any) -> bytes:
    return json.dumps(obj, separators=(",", ":"), allow_nan=False).encode()


def _env_float(name: str, default: float) -> float:
    try:
        v = float(os.environ.get(name, ""))
    except ValueError:
        return default
    return v if math.isfinite(v) and v > 0 else default


def web_dir() -> Path:
    return Path(os.environ.get("INTERSCENE_WEB_DIR") or REPO / "web" / "dist")


def examples_dir() -> Path:
    return Path(os.environ.get("INTERSCENE_EXAMPLES_DIR") or REPO / "examples")


# ---------------------------------------------------------------------------
# Keys in access logs
# ---------------------------------------------------------------------------

_KEY_IN_QUERY = re.compile(r"([?&]key=)[^&\s\"]*", re.IGNORECASE)


class RedactKeyFilter(logging.Filter):
    """Masks `key=...` query parameters in log records (uvicorn's access log
    writes the full request line, query string included)."""

    def filter(self, record: logging.LogRecord) -> bool:
        args = record.args
        if isinstance(args, tuple) and any(isinstance(a, str) and "key=" in a.lower() for a in args):
            record.args = tuple(_KEY_IN_QUERY.sub(r"\1***", a) if isinstance(a, str) else a for a in args)
        if isinstance(record.msg, str) and "key=" in record.msg.lower():
            record.msg = _KEY_IN_QUERY.sub(r"\1***", record.msg)
        return True


def _install_log_filter() -> None:
    logger = logging.getLogger("uvicorn.access")
    if not any(isinstance(f, RedactKeyFilter) for f in logger.filters):
        logger.addFilter(RedactKeyFilter())


_install_log_filter()


# ---------------------------------------------------------------------------
# The page
# ---------------------------------------------------------------------------

_ASSET_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.\-]{0,127}(/[A-Za-z0-9][A-Za-z0-9_.\-]{0,127}){0,3}$")
_ASSET_TYPES = {".js": "text/javascript", ".css": "text/css", ".html": "text/html", ".png": "image/png",
                ".svg": "image/svg+xml", ".map": _JSON, ".json": _JSON, ".ico": "image/x-icon",
                ".woff2": "font/woff2"}


def _page_missing() -> Response:
    return JSONResponse({"detail": "the preview page is not built: run `npm ci && npm run build` in web/"},
                        status_code=503)


@router.get("/preview", include_in_schema=False)
@router.get("/preview/", include_in_schema=False)
async def preview_page():
    index = web_dir() / "index.html"
    if not index.is_file():
        return _page_missing()
    return FileResponse(index, media_type="text/html; charset=utf-8",
                        headers={"Cache-Control": "no-cache", "X-Content-Type-Options": "nosniff"})


@router.get("/preview/{name:path}", include_in_schema=False)
async def preview_asset(name: str):
    """Built assets. Names carry a content hash (web/build.mjs), so they are cached
    for good; anything outside web/dist or of another type is a 404."""
    if not _ASSET_NAME.match(name) or ".." in name.split("/"):
        raise HTTPException(404, "not found")
    root = web_dir().resolve()
    path = (root / name).resolve()
    ext = path.suffix.lower()
    if root not in path.parents or ext not in _ASSET_TYPES or not path.is_file():
        raise HTTPException(404, "not found")
    immutable = name.startswith("assets/")
    headers = {"X-Content-Type-Options": "nosniff",
               "Cache-Control": "public, max-age=31536000, immutable" if immutable else "no-cache"}
    return FileResponse(path, media_type=_ASSET_TYPES.get(ext) or mimetypes.guess_type(name)[0], headers=headers)


# ---------------------------------------------------------------------------
# The character
# ---------------------------------------------------------------------------


def _r(v, nd: int = 6) -> list[float]:
    return [round(float(x), nd) for x in v]


@lru_cache(maxsize=1)
def character_doc() -> bytes:
    from simulation import humanoid as H

    bodies = []
    for i, b in enumerate(H.BODIES):
        bodies.append({
            "index": i, "name": b.name, "parent": b.parent, "pos": _r(b.pos), "mass": round(b.mass, 4),
            "geoms": [{"name": g.name, "type": g.kind, "size": _r(g.size), "pos": _r(g.pos), "quat": _r(g.quat)}
                      for g in b.geoms],
            "joints": [{"name": j.name, "axis": "xyz"[j.axis], "range_deg": list(j.range_deg)} for j in b.joints],
        })
    doc = {
        "units": "m", "up": "z", "quat_order": "wxyz",
        "body_names": list(H.BODY_NAMES),
        "bodies": bodies,
        "standing_root_height": H.STAND_ROOT_HEIGHT,
        "fps": round(1.0 / H.CONTROL_DT, 6),
        "geom_conventions": {
            "sphere": "size [radius]",
            "capsule": "size [radius, half_length]; axis along the geom's local z",
            "box": "size [half_x, half_y, half_z]",
            "frames": "geom pos/quat are in the body frame; body pos is the offset in the parent body "
                      "(rest pose: identity joint rotations); clips give every body's world pos/quat per frame",
        },
    }
    return _dumps(doc)


@_authed.get("/character", tags=["preview"])
async def get_character():
    """The character: 15 bodies (parent, offset in the parent) with their collision
    geoms (sphere / capsule / box, size and pose in the body frame), as the
    simulation builds them. Pose each body from a clip's body_pos / body_quat."""
    return Response(character_doc(), media_type=_JSON, headers={"Cache-Control": "max-age=3600"})


# ---------------------------------------------------------------------------
# Scene geometry
# ---------------------------------------------------------------------------


def _hex(rgba: str) -> str:
    r, g, b = (float(x) for x in rgba.split()[:3])
    return "#%02x%02x%02x" % tuple(max(0, min(255, round(c * 255))) for c in (r, g, b))


def _rot(yaw_deg: float) -> np.ndarray:
    a = math.radians(yaw_deg)
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _world(points: np.ndarray, position, yaw_deg: float) -> np.ndarray:
    return np.asarray(points, float) @ _rot(yaw_deg).T + np.asarray(position, float)


def _seat_doc(seat) -> dict:
    from simulation.furniture import SIT_TARGET_OFFSET

    return {"center": _r(seat.center, 5), "facing_yaw_deg": round(float(seat.facing_yaw_deg), 4),
            "height": round(float(seat.height), 5), "width": round(float(seat.width), 5),
            "depth": round(float(seat.depth), 5), "front_center": _r(seat.front_center, 5),
            "sit_target": _r(seat.sit_target(SIT_TARGET_OFFSET), 5)}


def _part_doc(part) -> dict:
    d = {"name": part.name, "shape": part.shape, "center": _r(part.center, 6), "yaw_deg": round(part.yaw_deg, 6)}
    if part.shape == "cylinder":
        d.update(radius=round(part.radius, 6), half_height=round(part.half_extents[2], 6))
    else:
        d["half_extents"] = _r(part.half_extents, 6)
    return d


def _object_geometry(obj, i: int, mesh_mode: str) -> dict:
    from simulation import furniture as F
    from simulation.scene_model import COLORS

    loc = ["scene", "objects", i]
    pos = np.array(obj.pose.position, float)
    yaw = float(obj.pose.yaw_deg)
    doc: dict[str, Any] = {"id": obj.id, "kind": obj.kind, "index": i, "position": _r(pos, 6),
                           "yaw_deg": yaw, "color": _hex(COLORS.get(obj.kind, COLORS["mesh"])),
                           "seatable": obj.kind in ("chair", "stool", "sofa", "mesh"), "seat": None,
                           "seat_error": None}
    if obj.kind in F.KINDS:
        from services.errors import InputError

        dims = F.dims_from_spec(obj.kind, obj.dims, loc=loc + ["dims"])
        try:
            furn = F.build_furniture(obj.kind, dims)
        except ValueError as exc:
            raise InputError(loc + ["dims"], str(exc)) from None
        parts = furn.posed_parts(list(pos), yaw)
        doc["parts"] = [_part_doc(p) for p in parts]
        doc["dims"] = furn.dims.to_dict()
        doc["seat"] = _seat_doc(furn.seat.posed(list(pos), yaw))
        corners = np.concatenate([p.corners() for p in parts])
        fp = np.concatenate([p.footprint() for p in parts])
        doc["footprint"] = [_r(p, 5) for p in F.convex_hull_2d(fp)]
    elif obj.kind == "box":
        sx, sy, sz = (float(v) for v in obj.size)
        part = F.Part("box", "box", (float(pos[0]), float(pos[1]), float(pos[2] + sz / 2)),
                      (sx / 2, sy / 2, sz / 2), yaw)
        doc["parts"] = [_part_doc(part)]
        corners = part.corners()
        doc["footprint"] = [_r(p, 5) for p in part.footprint()]
    else:  # mesh
        from simulation import meshes as M
        from services.errors import InputError

        asset = M.load_mesh_object(obj, loc)
        pieces = asset.hulls() if mesh_mode == "collision" else [asset.mesh]
        parts = []
        all_v = []
        for k, m in enumerate(pieces):
            v = _world(np.asarray(m.vertices, float), pos, yaw)
            all_v.append(v)
            parts.append({"name": f"hull{k}" if mesh_mode == "collision" else "mesh", "shape": "mesh",
                          "vertices": np.round(v, 5).ravel().tolist(),
                          "faces": np.asarray(m.faces, np.int64).ravel().tolist()})
        doc["parts"] = parts
        corners = np.concatenate(all_v)
        doc["footprint"] = [_r(p, 5) for p in F.convex_hull_2d(corners[:, :2])]
        try:
            doc["seat"] = _seat_doc(asset.seat().posed(list(pos), yaw))
        except InputError as exc:
            doc["seat"] = None
            doc["seat_error"] = exc.msg
            doc["seatable"] = False
    doc["aabb"] = {"min": _r(corners.min(axis=0), 5), "max": _r(corners.max(axis=0), 5)}
    return doc


def scene_geometry(data: Any, mesh_mode: str = "visual") -> dict:
    """The renderable geometry of a scene (a dict: a Scene, or {"scene": ...,
    "instruction": ...}). Raises SceneValidationError / InputError with locations."""
    from services.schemas import FieldError, SceneValidationError, parse_scene

    if isinstance(data, dict) and "scene" in data:
        extra = set(data) - {"scene", "instruction"}
        if extra:
            raise SceneValidationError([FieldError(loc=[sorted(extra)[0]], msg="unknown field (not allowed here)",
                                                   type="extra_forbidden")])
        scene, _ = parse_scene(data["scene"], data.get("instruction"))
    else:
        scene, _ = parse_scene(data)
    objects = [_object_geometry(o, i, mesh_mode) for i, o in enumerate(scene.objects)]
    start = list(scene.character.position)
    pts = [np.array([[start[0], start[1], 0.0], [start[0], start[1], 1.8]])]
    pts += [np.array([o["aabb"]["min"], o["aabb"]["max"]]) for o in objects]
    if scene.bounds is not None:
        pts.append(np.array([[*scene.bounds.min, 0.0], [*scene.bounds.max, 0.0]]))
    allp = np.concatenate(pts)
    return {
        "units": "m", "up": "z", "mesh_mode": mesh_mode,
        "objects": objects,
        "character": {"position": _r(start, 6), "yaw_deg": float(scene.character.yaw_deg)},
        "bounds": None if scene.bounds is None else {"min": _r(scene.bounds.min), "max": _r(scene.bounds.max)},
        "extent": {"min": _r(allp.min(axis=0), 4), "max": _r(allp.max(axis=0), 4)},
    }


def _geometry_from_body(body: bytes, mesh_mode: str) -> bytes:
    return _dumps(scene_geometry(decode_json_body(body), mesh_mode))


async def _raw_body(request: Request) -> bytes:
    return await request.body()


@_authed.post("/scenes/geometry", tags=["preview"],
              responses={422: {"description": 'invalid scene: {"detail": [{"loc": [...], "msg": "..."}]}'}},
              openapi_extra={"requestBody": {"required": True, "description":
                             'a Scene, or {"scene": Scene, "instruction": Instruction (optional)}',
                             "content": {"application/json": {"schema": {"type": "object"}}}}})
async def post_scene_geometry(body: bytes = Depends(_raw_body),
                              mesh: str = Query("visual", pattern="^(visual|collision)$",
                                                description="mesh objects: the visual triangles, or the "
                                                            "convex collision hulls the simulation uses")):
    """Validate a scene and return what to draw, in world coordinates (metres, z up):
    per object its parts — `box` (center, half_extents, yaw_deg), `cylinder` (center,
    radius, half_height, yaw_deg; upright), `mesh` (flat `vertices` [x, y, z, ...]
    and `faces` [i, j, k, ...]) — plus its colour, seat (with the sit target),
    floor footprint and bounding box; and the character's start, the bounds and the
    extent of it all. Furniture parts are exactly the primitives the MuJoCo model
    is built from."""
    return Response(await run_in_threadpool(_geometry_from_body, body, mesh), media_type=_JSON)


# ---------------------------------------------------------------------------
# Examples
# ---------------------------------------------------------------------------


def list_examples() -> list[dict]:
    out = []
    root = examples_dir()
    if not root.is_dir():
        return out
    for d in sorted(p for p in root.iterdir() if p.is_dir()):
        sp, ip = d / "scene.json", d / "instruction.json"
        if not sp.is_file():
            continue
        try:
            scene = json.loads(sp.read_text())
            instruction = json.loads(ip.read_text()) if ip.is_file() else None
        except (OSError, ValueError) as exc:
            log.warning("example %s is unreadable: %s", d.name, exc)
            continue
        objs = scene.get("objects", []) if isinstance(scene, dict) else []
        acts = (instruction or {}).get("actions", []) if isinstance(instruction, dict) else []
        out.append({"name": d.name, "title": d.name.replace("_", " "),
                    "summary": f"{len(objs)} objects, {len(acts)} actions",
                    "scene": scene, "instruction": instruction})
    return out


@_authed.get("/examples", tags=["preview"])
def get_examples():
    """The example scenes with their instructions (the repository's examples/)."""
    return Response(_dumps({"examples": list_examples()}), media_type=_JSON)


# ---------------------------------------------------------------------------
# Job events (SSE)
# ---------------------------------------------------------------------------


def _presented_keys(request: Request) -> list[str]:
    out = []
    scheme, _, token = request.headers.get("authorization", "").partition(" ")
    if scheme.lower() == "bearer" and token.strip():
        out.append(token.strip())
    q = request.query_params.get(QUERY_KEY)
    if q:
        out.append(q)
    c = request.cookies.get(COOKIE_NAME)
    if c:
        out.append(unquote(c))
    return out


async def require_key_any(request: Request) -> str:
    """Like api.auth.require_api_key, but also takes the key from the `key` query
    parameter or the `interscene_key` cookie (EventSource cannot send headers)."""
    from api.auth import client_id_for, keyring_for

    ring = keyring_for(request.app)
    if not ring.enabled:
        request.state.client = ""
        return ""
    keys = ring.keys()
    ok_key = None
    for k in _presented_keys(request):
        if check_key(k, keys) and ok_key is None:
            ok_key = k
    if ok_key is None:
        raise HTTPException(status_code=401, detail="missing or invalid API key",
                            headers={"WWW-Authenticate": "Bearer"})
    request.state.client = client_id_for(ok_key)
    return request.state.client


def _sse(event: str, data: Any, event_id: int | None = None) -> str:
    lines = []
    if event_id is not None:
        lines.append(f"id: {event_id}")
    lines.append(f"event: {event}")
    for line in json.dumps(data, separators=(",", ":"), default=str).splitlines() or [""]:
        lines.append(f"data: {line}")
    return "\n".join(lines) + "\n\n"


def _record_payload(raw: dict) -> dict:
    return record_from_hash(raw).model_dump(mode="json")


async def _event_stream(request: Request, job_id: str, first: dict) -> AsyncIterator[str]:
    q = request.app.state.aqueue
    poll = _env_float("INTERSCENE_SSE_POLL_S", 0.25)
    heartbeat = _env_float("INTERSCENE_SSE_HEARTBEAT_S", 15.0)
    max_s = _env_float("INTERSCENE_SSE_MAX_S", 300.0)
    t0 = last_sent = time.monotonic()
    seq = 0
    last = None
    raw: dict | None = first
    yield f"retry: 2000\n: job {job_id}\n\n"
    while True:
        if raw is None:
            try:
                raw = await q.get_raw(job_id)
            except redis.RedisError as exc:
                log.warning("events for %s: redis error: %s", job_id, exc)
                yield _sse("problem", {"detail": "the job store is unavailable; reconnecting",
                                       "retry": True})
                return
        if not raw:
            yield _sse("problem", {"detail": f"job {job_id} not found (expired or deleted)", "retry": False})
            return
        payload = _record_payload(raw)
        now = time.monotonic()
        if payload != last:
            seq += 1
            last = payload
            yield _sse("status", payload, seq)
            last_sent = now
        if payload["status"] in ("succeeded", "failed", "canceled"):
            yield _sse("end", payload, seq)
            return
        if now - last_sent >= heartbeat:
            yield f": keepalive {int(now - t0)}\n\n"
            last_sent = now
        if now - t0 >= max_s:
            yield _sse("reconnect", {"detail": "stream time limit; reconnect for more"})
            return
        await asyncio.sleep(poll)
        raw = None


@_events.get("/jobs/{job_id}/events", tags=["jobs"],
             responses={200: {"content": {"text/event-stream": {}},
                              "description": "events `status` (the job record, on every change), `end` "
                                             "(the final record; the stream then closes), `problem` "
                                             "(job gone / store unavailable), `reconnect` (time limit); "
                                             "comment lines as heartbeats"},
                        401: {"description": "missing or invalid API key"},
                        404: {"description": "unknown or expired job"}})
async def job_events(job_id: str, request: Request, _client: str = Depends(require_key_any)):
    """Live status and progress of a job as Server-Sent Events, until it finishes.
    The API key may come as a Bearer header, an `interscene_key` cookie or `?key=`."""
    if not JOB_ID_RE.match(job_id):
        raise HTTPException(404, f"job {job_id!r} not found")
    raw = await request.app.state.aqueue.get_raw(job_id)
    if not raw:
        raise HTTPException(404, f"job {job_id!r} not found (unknown or expired)")
    return StreamingResponse(_event_stream(request, job_id, raw), media_type="text/event-stream",
                             headers={"Cache-Control": "no-cache, no-transform", "X-Accel-Buffering": "no"})


router.include_router(_authed)
router.include_router(_events)

__all__ = ["router", "scene_geometry", "character_doc", "list_examples", "require_key_any", "RedactKeyFilter"]
