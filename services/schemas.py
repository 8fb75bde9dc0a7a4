"""Shared data contracts: scene, instruction, job request/record, job result.

Units: metres; z is up; the floor is z = 0; yaw is about +z in degrees, 0 = facing +x,
counter-clockwise positive. Positions of objects are their base centre on the floor
(furniture/box) or the mesh's local origin (mesh). What needs a mesh's geometry
(parsing, units, the floor, its seat) is checked by simulation.meshes, not here.

User-facing models forbid unknown fields and reject non-finite numbers. Size limits
(objects, actions, path points, base64 bytes) come from `services.config`.

Errors are reported as `FieldError(loc, msg)`; `parse_job_request()` returns a
validated `JobRequest` or raises `SceneValidationError` with every problem found
(pydantic errors and cross-field checks), with locations like
["instruction", "actions", 2, "object"].
"""
from __future__ import annotations

import base64
import binascii
import json
import math
from dataclasses import dataclass, field
from datetime import datetime
from enum import Enum
from typing import Annotated, Any, Callable, Literal, Union

from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Discriminator,
    Field,
    Tag,
    ValidationError,
    WithJsonSchema,
    field_validator,
    model_validator,
)

from services.config import get_settings
from services.errors import InputError

# ---------------------------------------------------------------------------
# Scalars and vectors
# ---------------------------------------------------------------------------

_COORD = 1000.0  # static JSON-schema bound; the runtime bound is settings.max_coord

Finite = Annotated[float, Field(strict=True, allow_inf_nan=False)]
Coord = Annotated[float, Field(strict=True, allow_inf_nan=False, ge=-_COORD, le=_COORD)]
Angle = Annotated[float, Field(strict=True, allow_inf_nan=False, ge=-3600.0, le=3600.0)]
Vec2 = tuple[Coord, Coord]
Vec3 = tuple[Coord, Coord, Coord]

ObjectId = Annotated[
    str,
    Field(
        strict=True,
        min_length=1,
        max_length=64,
        pattern=r"^[A-Za-z0-9][A-Za-z0-9_.\-]*$",
        description="letters, digits, '_', '-', '.'; starts with a letter or digit",
    ),
]


def _pos(hi: float, *, zero_ok: bool = False):
    if zero_ok:
        return Annotated[float, Field(strict=True, allow_inf_nan=False, ge=0.0, le=hi)]
    return Annotated[float, Field(strict=True, allow_inf_nan=False, gt=0.0, le=hi)]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=False)


# ---------------------------------------------------------------------------
# Scene
# ---------------------------------------------------------------------------


class Pose(_Strict):
    position: Vec3 = Field(description="[x, y, z] in metres; furniture/box: base centre, z = 0 on the floor; "
                                        "mesh: where the mesh's origin goes")
    yaw_deg: Angle = Field(0.0, description="rotation about +z in degrees; 0 = the object's front faces +x")


class FurnitureDims(_Strict):
    """Optional overrides; anything left out takes the kind's default from
    `simulation.furniture.default_dims(kind)`."""

    seat_height: _pos(1.5) | None = None
    seat_width: _pos(5.0) | None = None
    seat_depth: _pos(3.0) | None = None
    back_height: _pos(2.0, zero_ok=True) | None = Field(None, description="0 = no back")
    arm_height: _pos(1.5, zero_ok=True) | None = Field(None, description="0 = no arms")
    round_seat: Annotated[bool, Field(strict=True)] | None = Field(
        None, description="stools only: a round seat of diameter seat_width")


class _ObjectBase(_Strict):
    id: ObjectId
    pose: Pose


class Furniture(_ObjectBase):
    kind: Literal["chair", "stool", "sofa"]
    dims: FurnitureDims | None = None


class Box(_ObjectBase):
    kind: Literal["box"]
    size: tuple[_pos(20.0), _pos(20.0), _pos(20.0)] = Field(
        description="[sx, sy, sz] full extents in metres; rests on the floor")


class MeshPath(_Strict):
    path: Annotated[str, Field(strict=True, min_length=1, max_length=512)] = Field(
        description="relative path under the server's mesh directory")

    @field_validator("path")
    @classmethod
    def _safe_relative(cls, v: str) -> str:
        parts = v.replace("\\", "/").split("/")
        if v.startswith(("/", "\\")) or (len(v) > 1 and v[1] == ":"):
            raise ValueError("must be a relative path under the server's mesh directory")
        if any(p == ".." for p in parts):
            raise ValueError("must not contain '..'")
        if "\x00" in v:
            raise ValueError("must not contain NUL characters")
        return v


class MeshData(_Strict):
    data: Annotated[str, Field(strict=True, min_length=1)] = Field(description="base64-encoded file")
    format: Literal["obj", "glb", "stl"]

    @field_validator("data")
    @classmethod
    def _base64(cls, v: str) -> str:
        limit = get_settings().max_mesh_b64_bytes
        if len(v) > limit:
            raise ValueError(f"base64 mesh is {len(v)} bytes; the limit is {limit}")
        try:
            base64.b64decode(v, validate=True)
        except (binascii.Error, ValueError):
            raise ValueError("is not valid base64") from None
        return v

    def decoded(self) -> bytes:
        return base64.b64decode(self.data, validate=True)


def _mesh_tag(v: Any) -> str | None:
    if isinstance(v, dict):
        if "data" in v:
            return "data"
        if "path" in v:
            return "path"
        return None
    if isinstance(v, MeshData):
        return "data"
    if isinstance(v, MeshPath):
        return "path"
    return None


MeshSource = Annotated[
    Union[Annotated[MeshPath, Tag("path")], Annotated[MeshData, Tag("data")]],
    Discriminator(
        _mesh_tag,
        custom_error_type="mesh_source",
        custom_error_message='must be {"path": ...} or {"data": <base64>, "format": "obj"|"glb"|"stl"}',
    ),
]


def _scale_to_triple(v: Any) -> Any:
    if isinstance(v, bool):
        return v  # let validation reject it
    if isinstance(v, (int, float)):
        return (v, v, v)
    return v


Scale = Annotated[
    tuple[_pos(100.0), _pos(100.0), _pos(100.0)],
    BeforeValidator(_scale_to_triple),
    WithJsonSchema({
        "anyOf": [
            {"type": "number", "exclusiveMinimum": 0, "maximum": 100},
            {"type": "array", "minItems": 3, "maxItems": 3,
             "items": {"type": "number", "exclusiveMinimum": 0, "maximum": 100}},
        ],
        "description": "uniform scale or [sx, sy, sz]; normalised to 3 floats",
    }),
]


class MeshSeat(_Strict):
    position: Vec3 = Field(description="seat-top point in object coordinates (after up_axis and scale; "
                                        "moved with the mesh by ground)")
    facing_yaw_deg: Angle = Field(0.0, description="direction a seated person faces, object coordinates")


def _source_format(source: Any) -> str | None:
    if isinstance(source, MeshData):
        return source.format
    if isinstance(source, MeshPath):
        return source.path.rsplit(".", 1)[-1].lower() if "." in source.path else None
    return None


class MeshObject(_ObjectBase):
    """A user mesh placed with its origin at pose.position (see "Furniture meshes"
    in the README and simulation.meshes)."""

    kind: Literal["mesh"]
    mesh: MeshSource
    scale: Scale | None = None
    up_axis: Literal["z", "y"] = Field(
        "z", description='OBJ/STL only: the axis the file has up; "y" turns a y-up file z-up, '
                         "(x, y, z) -> (x, -z, y). GLB files are always read +y up, as glTF defines")
    ground: Annotated[bool, Field(strict=True)] = Field(
        False, description="true: move the mesh up or down so its lowest vertex is on the floor (whatever pose "
                           "z says); false: a mesh reaching more than 1 cm below the floor is refused")
    seat: MeshSeat | None = None

    @field_validator("up_axis")
    @classmethod
    def _glb_is_y_up(cls, v: str, info) -> str:
        # runs only when up_axis is given: a GLB says "y" or nothing
        if _source_format(info.data.get("mesh")) == "glb" and v != "y":
            raise ValueError('GLB files are +y up by the glTF standard and are read so; up_axis is for OBJ and STL')
        return v


SceneObject = Annotated[Union[Furniture, Box, MeshObject], Field(discriminator="kind")]
SEATABLE_KINDS = ("chair", "stool", "sofa", "mesh")


class Character(_Strict):
    position: Vec2 = Field(description="[x, y] start position on the floor")
    yaw_deg: Angle = 0.0


class Bounds(_Strict):
    min: Vec2
    max: Vec2

    @model_validator(mode="after")
    def _ordered(self) -> "Bounds":
        if not (self.min[0] < self.max[0] and self.min[1] < self.max[1]):
            raise ValueError("bounds.min must be smaller than bounds.max in both x and y")
        return self

    def contains(self, p: tuple[float, float] | list[float]) -> bool:
        return self.min[0] <= p[0] <= self.max[0] and self.min[1] <= p[1] <= self.max[1]


def _limit_len(v: Any, limit: int, what: str) -> Any:
    if isinstance(v, (list, tuple)) and len(v) > limit:
        raise ValueError(f"has {len(v)} {what}; the limit is {limit}")
    return v


class Scene(_Strict):
    version: Literal[1] = 1
    objects: list[SceneObject] = Field(default_factory=list)
    character: Character
    bounds: Bounds | None = None

    @field_validator("objects", mode="before")
    @classmethod
    def _max_objects(cls, v: Any) -> Any:
        return _limit_len(v, get_settings().max_objects, "objects")

    @field_validator("objects")
    @classmethod
    def _unique_ids_and_mesh_budget(cls, v: list) -> list:
        seen: dict[str, int] = {}
        for i, obj in enumerate(v):
            if obj.id in seen:
                raise ValueError(f"duplicate object id {obj.id!r} (objects {seen[obj.id]} and {i})")
            seen[obj.id] = i
        total = sum(len(o.mesh.data) for o in v if isinstance(o, MeshObject) and isinstance(o.mesh, MeshData))
        limit = get_settings().max_total_mesh_b64_bytes
        if total > limit:
            raise ValueError(f"embedded meshes total {total} base64 bytes; the limit is {limit}")
        return v

    def object_by_id(self, object_id: str):
        for obj in self.objects:
            if obj.id == object_id:
                return obj
        return None


# ---------------------------------------------------------------------------
# Instruction
# ---------------------------------------------------------------------------


# A seat of a multi-seat object (a sofa's cushions, a mesh's found places), numbered
# from 0 at the sitter's left; validation (POST /v1/scenes/validate) lists them.
SeatNumber = Annotated[int, Field(strict=True, ge=0, le=63)]


class Sit(_Strict):
    do: Literal["sit"]
    object: ObjectId
    seat: SeatNumber | None = Field(
        None, description="which seat of a multi-seat object, from 0 at the sitter's left (the object's "
                          "`seats` in validation); default: the seat nearest the character")


class GetUp(_Strict):
    do: Literal["get_up"]


class WalkTo(_Strict):
    do: Literal["walk_to"]
    object: ObjectId | None = None
    position: Vec2 | None = None

    @model_validator(mode="after")
    def _exactly_one(self) -> "WalkTo":
        if (self.object is None) == (self.position is None):
            raise ValueError('walk_to needs exactly one of "object" or "position"')
        return self


class Follow(_Strict):
    do: Literal["follow"]
    path: list[Vec2] = Field(min_length=2, description="[[x, y], ...], at least 2 points")

    @field_validator("path", mode="before")
    @classmethod
    def _max_points(cls, v: Any) -> Any:
        return _limit_len(v, get_settings().max_path_points, "points")


class Idle(_Strict):
    do: Literal["idle"]
    seconds: Annotated[float, Field(strict=True, allow_inf_nan=False, gt=0.0, le=60.0)]


Action = Annotated[Union[Sit, GetUp, WalkTo, Follow, Idle], Field(discriminator="do")]


class Instruction(_Strict):
    actions: list[Action] = Field(min_length=1)

    @field_validator("actions", mode="before")
    @classmethod
    def _max_actions(cls, v: Any) -> Any:
        return _limit_len(v, get_settings().max_actions, "actions")


# ---------------------------------------------------------------------------
# Jobs
# ---------------------------------------------------------------------------

# The clip (npz, json) and the exports the worker makes beside it when asked for at
# submit (bvh, glb, mp4: services/exports; the API then serves the stored file).
ResultFormat = Literal["npz", "json", "bvh", "glb", "mp4"]
# Walking speeds (m/s) the shipped follow policy tracks: trained on timed paths of up
# to 1.5 m/s (training.tasks.follow.TrajectoryStyle); through the service (issue 23:
# straight, round-a-box and sit-to-sit walks at fixed speeds) it keeps 0.5-1.5 m/s at
# 2-5 cm mean error with every job ending, and cruises at the asked speed.
WALK_SPEED_RANGE = (0.5, 1.5)
# options.style: the ranges each one draws from are worker.scheduler.STYLES.
WalkStyle = Literal["default", "brisk", "relaxed"]


class JobOptions(_Strict):
    seed: Annotated[int, Field(strict=True, ge=0, le=2**32 - 1)] = Field(
        0, description="the character: walking speed, paths, approach to seats and pauses are drawn from it "
                       "(seed 0: the style's reference character); the same seed gives the same clip")
    max_seconds: Annotated[float, Field(strict=True, allow_inf_nan=False, gt=0.0)] | None = Field(
        None, description="cap on simulated seconds (bounded by the server's limit)")
    formats: list[ResultFormat] = Field(
        default_factory=lambda: ["npz", "json"], min_length=1,
        description="files the worker stores: the clip as npz and/or json, and bvh, glb, mp4 made from it with "
                    "the scene (without npz or json the clip is kept as npz too)")
    speed: Annotated[float, Field(strict=True, allow_inf_nan=False)] | None = Field(
        None, description=f"walking speed of every planned walk, m/s ({WALK_SPEED_RANGE[0]:g}-"
                          f"{WALK_SPEED_RANGE[1]:g}, the speeds the walking policy tracks); default: drawn from "
                          "the seed within the style's range",
        json_schema_extra={"minimum": WALK_SPEED_RANGE[0], "maximum": WALK_SPEED_RANGE[1]})
    style: WalkStyle = Field(
        "default", description="the ranges the seed draws from: default, brisk (faster walks, shorter pauses) "
                               "or relaxed (slower walks, longer pauses); README, \"Job options\"")

    @field_validator("speed")
    @classmethod
    def _trained_speed(cls, v: float | None) -> float | None:
        lo, hi = WALK_SPEED_RANGE
        if v is not None and not lo <= v <= hi:
            raise ValueError(f"must be within {lo:g}-{hi:g} m/s, the walking speeds the walking policy tracks")
        return v

    @field_validator("max_seconds")
    @classmethod
    def _cap(cls, v: float | None) -> float | None:
        limit = get_settings().max_sim_seconds
        if v is not None and v > limit:
            raise ValueError(f"must be at most {limit:g} seconds")
        return v

    @field_validator("formats")
    @classmethod
    def _unique(cls, v: list[str]) -> list[str]:
        if len(set(v)) != len(v):
            raise ValueError("formats must not repeat")
        return v


MAX_METADATA_DEPTH = 32


def _depth(v: Any) -> int:
    """Nesting depth of lists/dicts, iteratively (no recursion on user data)."""
    deepest, stack = 0, [(v, 1)]
    while stack:
        x, d = stack.pop()
        if isinstance(x, dict):
            x = list(x.values())
        if isinstance(x, (list, tuple)):
            deepest = max(deepest, d)
            if d > MAX_METADATA_DEPTH:
                return d
            stack.extend((y, d + 1) for y in x)
    return deepest


def _check_metadata(v: dict | None) -> dict | None:
    if v is None:
        return v
    if _depth(v) > MAX_METADATA_DEPTH:
        raise ValueError(f"is nested more than {MAX_METADATA_DEPTH} levels deep")
    try:
        n = len(json.dumps(v, allow_nan=False))
    except ValueError:
        raise ValueError("must be JSON with finite numbers") from None
    limit = get_settings().max_metadata_bytes
    if n > limit:
        raise ValueError(f"is {n} bytes as JSON; the limit is {limit}")
    return v


def _check_callback_url(v: str | None) -> str | None:
    """Syntax only (http/https with a host); which hosts are allowed is the server's
    policy (services.webhooks.check_callback_url)."""
    if v is None:
        return v
    from urllib.parse import urlsplit

    limit = get_settings().max_callback_url_len
    if len(v) > limit:
        raise ValueError(f"is {len(v)} characters; the limit is {limit}")
    if any(c.isspace() or ord(c) < 0x20 for c in v):
        raise ValueError("must not contain whitespace or control characters")
    try:
        u = urlsplit(v)
        port = u.port
    except ValueError as exc:
        raise ValueError(f"is not a valid URL ({exc})") from None
    if u.scheme not in ("http", "https"):
        raise ValueError("must be an http:// or https:// URL")
    if not u.hostname:
        raise ValueError("must name a host")
    if u.username is not None or u.password is not None:
        raise ValueError("must not contain credentials; webhooks are signed instead")
    if port == 0:
        raise ValueError("must not use port 0")
    return v


CallbackUrl = Annotated[str, Field(strict=True, min_length=1, max_length=65536)]


class _CallerFields(_Strict):
    """Validation of the caller's `metadata` and `callback_url`, shared by jobs and batches
    (each declares the fields with its own description)."""

    @field_validator("metadata", check_fields=False)
    @classmethod
    def _metadata_size(cls, v: dict | None) -> dict | None:
        return _check_metadata(v)

    @field_validator("callback_url", check_fields=False)
    @classmethod
    def _callback(cls, v: str | None) -> str | None:
        return _check_callback_url(v)


class JobRequest(_CallerFields):
    scene: Scene
    instruction: Instruction
    options: JobOptions = Field(default_factory=JobOptions)
    metadata: dict[str, Any] | None = Field(None, description="free-form; returned untouched")
    callback_url: CallbackUrl | None = Field(
        None, description="POSTed the final job record when the job finishes (signed, see docs/pipeline.md)")



class JobStatus(str, Enum):
    queued = "queued"
    running = "running"
    succeeded = "succeeded"
    failed = "failed"
    canceled = "canceled"

    @property
    def finished(self) -> bool:
        return self in (JobStatus.succeeded, JobStatus.failed, JobStatus.canceled)


class JobRecord(BaseModel):
    model_config = ConfigDict(extra="ignore")

    id: str
    status: JobStatus
    progress: float = Field(0.0, ge=0.0, le=1.0)
    created_at: datetime
    started_at: datetime | None = None
    finished_at: datetime | None = None
    attempts: int = 0
    error: str | None = None
    metrics: dict[str, Any] | None = None
    formats: list[str] = Field(default_factory=list, description="result formats available for download")
    metadata: dict[str, Any] | None = None
    cancel_requested: bool = False
    batch_id: str | None = Field(None, description="the batch this job belongs to")
    batch_index: int | None = Field(None, description="position in the batch: instruction index * seeds + seed index")


class JobSubmitted(BaseModel):
    id: str
    status: JobStatus


class JobList(BaseModel):
    jobs: list[JobRecord]
    next_cursor: str | None = None


@dataclass
class JobResult:
    """What `worker.pipeline.run_job` returns.

    files: format -> bytes, e.g. {"npz": ..., "json": ...}
    metrics: free-form numbers/strings about the run
    error: set when the simulation failed (fell, diverged): the job is failed with
        this reason, but the partial clip files are still stored.
    """

    files: dict[str, bytes] = field(default_factory=dict)
    metrics: dict[str, Any] = field(default_factory=dict)
    error: str | None = None


# Signature of worker.pipeline.run_job, for reference and type checking.
RunJob = Callable[
    [Scene, Instruction, JobOptions, Callable[[float], None], Callable[[], bool]], JobResult
]

# ---------------------------------------------------------------------------
# Errors
# ---------------------------------------------------------------------------


class FieldError(BaseModel):
    loc: list[Union[str, int]]
    msg: str
    type: str = "value_error"

    def as_dict(self) -> dict:
        return {"loc": list(self.loc), "msg": self.msg, "type": self.type}


class SceneValidationError(Exception):
    """One or more problems with a job's input; `errors` lists them all."""

    def __init__(self, errors: list[FieldError]):
        self.errors = list(errors)
        super().__init__("; ".join(f"{'.'.join(map(str, e.loc))}: {e.msg}" for e in self.errors))

    def as_list(self) -> list[dict]:
        return [e.as_dict() for e in self.errors]


_OBJECT_TAGS = {"chair", "stool", "sofa", "box", "mesh"}
_ACTION_TAGS = {"sit", "get_up", "walk_to", "follow", "idle"}


def _clean_loc(loc: tuple) -> list:
    """Drop the discriminator tags pydantic inserts into union locations, so
    ["objects", 0, "chair", "pose"] reads ["objects", 0, "pose"]."""
    out: list = []
    i = 0
    loc = list(loc)
    while i < len(loc):
        part = loc[i]
        out.append(part)
        nxt = loc[i + 1] if i + 1 < len(loc) else None
        nxt2 = loc[i + 2] if i + 2 < len(loc) else None
        if part in ("objects", "actions") and isinstance(nxt, int):
            tags = _OBJECT_TAGS if part == "objects" else _ACTION_TAGS
            out.append(nxt)
            i += 2
            if nxt2 in tags:
                i += 1
            continue
        if part == "mesh" and nxt in ("path", "data") and len(loc) > i + 2:
            i += 2  # ["mesh", "data", "format"] -> ["mesh", "format"]
            continue
        i += 1
    return out


def _readable(err: dict) -> str:
    msg = err.get("msg", "invalid value")
    t = err.get("type", "")
    if t == "finite_number":
        return "must be a finite number (NaN and infinity are not allowed)"
    if t == "extra_forbidden":
        return "unknown field (not allowed here)"
    if t == "missing":
        return "field required"
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, "):]
    return msg


def field_errors_from_pydantic(exc: ValidationError, prefix: list | tuple = ()) -> list[FieldError]:
    # A model-level check (e.g. "exactly one of a or b") has no location of its own:
    # report it at ["body"] (as the JSON decoding errors are), never with an empty loc.
    return [
        FieldError(loc=(list(prefix) + _clean_loc(e["loc"])) or ["body"], msg=_readable(e),
                   type=e.get("type", "value_error"))
        for e in exc.errors(include_url=False)
    ]


def field_error_from_input_error(exc: InputError) -> FieldError:
    return FieldError(loc=list(exc.loc), msg=exc.msg, type="input_error")


# ---------------------------------------------------------------------------
# Cross-field checks
# ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Footprint:
    """A floor rectangle (centre, yaw, half extents) or, with half_extents None, a circle."""

    center: tuple[float, float]
    yaw_deg: float = 0.0
    half_extents: tuple[float, float] | None = None
    radius: float = 0.3

    def contains(self, p: tuple[float, float] | list[float], margin: float = 0.0) -> bool:
        dx, dy = p[0] - self.center[0], p[1] - self.center[1]
        if self.half_extents is None:
            return math.hypot(dx, dy) < self.radius + margin
        a = math.radians(self.yaw_deg)
        lx = math.cos(a) * dx + math.sin(a) * dy  # into the object frame
        ly = -math.sin(a) * dx + math.cos(a) * dy
        return abs(lx) < self.half_extents[0] + margin and abs(ly) < self.half_extents[1] + margin


DEFAULT_FOOTPRINT_RADIUS = 0.3


def _default_dim(kind: str, name: str) -> float | None:
    try:
        from simulation.furniture import default_dims  # another component; optional
    except Exception:
        return None
    try:
        d = default_dims(kind)
    except Exception:
        return None
    value = d.get(name) if isinstance(d, dict) else getattr(d, name, None)
    try:
        return float(value) if value is not None else None
    except (TypeError, ValueError):
        return None


def object_footprint(obj) -> Footprint:
    """Floor footprint used for the start-position check. Furniture: seat width x
    depth (front along the object's +x, so depth is local x); box: its size; mesh and
    anything unknown: a 0.3 m circle around the position. Replaceable by a geometry
    module with a better one."""
    cx, cy = obj.pose.position[0], obj.pose.position[1]
    yaw = obj.pose.yaw_deg
    if isinstance(obj, Box):
        return Footprint((cx, cy), yaw, (obj.size[0] / 2, obj.size[1] / 2))
    if isinstance(obj, Furniture):
        dims = obj.dims or FurnitureDims()
        width = dims.seat_width or _default_dim(obj.kind, "seat_width")
        depth = dims.seat_depth or _default_dim(obj.kind, "seat_depth")
        if width and depth:
            return Footprint((cx, cy), yaw, (depth / 2, width / 2))
    return Footprint((cx, cy), radius=DEFAULT_FOOTPRINT_RADIUS)


# Others may replace this (e.g. with the geometry module's footprint).
footprint_fn: Callable[[Any], Footprint] = object_footprint


def validate_job(scene: Scene, instruction: Instruction | None = None, *,
                 prefix_scene: list | tuple = ("scene",),
                 prefix_instruction: list | tuple = ("instruction",)) -> list[FieldError]:
    """Cross-field checks that the models alone cannot do. Returns [] when all is well."""
    errors: list[FieldError] = []
    ps, pi = list(prefix_scene), list(prefix_instruction)
    settings = get_settings()
    lim = settings.max_coord

    def coord_ok(p) -> bool:
        return all(abs(c) <= lim for c in p)

    # Positions against the runtime coordinate limit (the schema has a static one).
    for i, obj in enumerate(scene.objects):
        if not coord_ok(obj.pose.position):
            errors.append(FieldError(loc=ps + ["objects", i, "pose", "position"],
                                     msg=f"coordinates must be within +-{lim:g} m"))
    start = scene.character.position
    if not coord_ok(start):
        errors.append(FieldError(loc=ps + ["character", "position"], msg=f"coordinates must be within +-{lim:g} m"))

    if scene.bounds is not None and not scene.bounds.contains(start):
        errors.append(FieldError(loc=ps + ["character", "position"],
                                 msg=f"start position {list(start)} is outside the scene bounds"))

    for i, obj in enumerate(scene.objects):
        try:
            fp = footprint_fn(obj)
        except Exception:
            fp = Footprint((obj.pose.position[0], obj.pose.position[1]), radius=DEFAULT_FOOTPRINT_RADIUS)
        if fp.contains(start):
            errors.append(FieldError(
                loc=ps + ["character", "position"],
                msg=f"the character starts inside object {obj.id!r} (objects[{i}]); move it clear of the footprint"))

    if instruction is None:
        return errors

    ids = {o.id: o for o in scene.objects}
    for j, act in enumerate(instruction.actions):
        loc = pi + ["actions", j]
        obj_id = getattr(act, "object", None)
        if obj_id is not None:
            if obj_id not in ids:
                known = ", ".join(repr(k) for k in list(ids)[:10]) or "none"
                errors.append(FieldError(loc=loc + ["object"],
                                         msg=f"unknown object id {obj_id!r} (scene objects: {known})"))
            elif isinstance(act, Sit) and ids[obj_id].kind not in SEATABLE_KINDS:
                errors.append(FieldError(loc=loc + ["object"],
                                         msg=f"object {obj_id!r} is a {ids[obj_id].kind}; "
                                             f"sit needs a chair, stool, sofa or mesh"))
        if isinstance(act, WalkTo) and act.position is not None:
            if not coord_ok(act.position):
                errors.append(FieldError(loc=loc + ["position"], msg=f"coordinates must be within +-{lim:g} m"))
            elif scene.bounds is not None and not scene.bounds.contains(act.position):
                errors.append(FieldError(loc=loc + ["position"],
                                         msg=f"position {list(act.position)} is outside the scene bounds"))
        if isinstance(act, Follow):
            for k, p in enumerate(act.path):
                if not coord_ok(p):
                    errors.append(FieldError(loc=loc + ["path", k], msg=f"coordinates must be within +-{lim:g} m"))
                elif scene.bounds is not None and not scene.bounds.contains(p):
                    errors.append(FieldError(loc=loc + ["path", k],
                                             msg=f"path point {list(p)} is outside the scene bounds"))
    return errors


def check_job(scene: Scene, instruction: Instruction | None = None) -> None:
    """Like validate_job but raises SceneValidationError."""
    errors = validate_job(scene, instruction)
    if errors:
        raise SceneValidationError(errors)


def parse_job_request(data: Any) -> JobRequest:
    """Validate a raw JobRequest (dict) fully: schema + cross-field checks."""
    try:
        req = JobRequest.model_validate(data)
    except ValidationError as exc:
        raise SceneValidationError(field_errors_from_pydantic(exc)) from None
    except RecursionError:
        raise SceneValidationError([FieldError(loc=[], msg="input nested too deeply", type="too_deep")]) from None
    errors = validate_job(req.scene, req.instruction)
    if errors:
        raise SceneValidationError(errors)
    return req


def parse_scene(data: Any, instruction: Any = None) -> tuple[Scene, Instruction | None]:
    """Validate a scene and optional instruction (as for POST /v1/scenes/validate)."""
    errors: list[FieldError] = []
    scene = instr = None
    try:
        scene = Scene.model_validate(data)
    except ValidationError as exc:
        errors += field_errors_from_pydantic(exc, ["scene"])
    if instruction is not None:
        try:
            instr = Instruction.model_validate(instruction)
        except ValidationError as exc:
            errors += field_errors_from_pydantic(exc, ["instruction"])
    if scene is not None and (instruction is None or instr is not None):
        errors += validate_job(scene, instr)
    if errors:
        raise SceneValidationError(errors)
    return scene, instr



# ---------------------------------------------------------------------------
# Batches and usage
# ---------------------------------------------------------------------------

Seed = Annotated[int, Field(strict=True, ge=0, le=2**32 - 1)]


class SeedRange(_Strict):
    start: Seed = 0
    count: Annotated[int, Field(strict=True, ge=1)]

    @model_validator(mode="after")
    def _in_range(self) -> "SeedRange":
        if self.start + self.count - 1 > 2**32 - 1:
            raise ValueError("start + count - 1 must be at most 2**32 - 1")
        return self

    def values(self) -> list[int]:
        return list(range(self.start, self.start + self.count))


class BatchRequest(_CallerFields):
    """One scene, fanned out to one job per (instruction, seed): job `batch_index` is
    instruction index * number of seeds + seed index."""

    scene: Scene
    instruction: Instruction | None = Field(None, description="one instruction (or use `instructions`)")
    instructions: list[Instruction] | None = Field(None, min_length=1, description="several instructions")
    seeds: SeedRange | list[Seed] | None = Field(
        None, description="{start, count} or a list; default: options.seed alone")
    options: JobOptions = Field(default_factory=JobOptions, description="for every job; the seed is replaced")
    metadata: dict[str, Any] | None = Field(None, description="free-form; returned untouched on the batch and "
                                                              "on each of its jobs")
    callback_url: CallbackUrl | None = Field(
        None, description="POSTed each job's final record, then the batch's once all jobs finished")


    @field_validator("seeds")
    @classmethod
    def _seeds(cls, v):
        if isinstance(v, list):
            if not v:
                raise ValueError("must not be empty")
            if len(set(v)) != len(v):
                raise ValueError("seeds must not repeat")
        return v

    @model_validator(mode="after")
    def _one_kind_and_size(self) -> "BatchRequest":
        if (self.instruction is None) == (self.instructions is None):
            raise ValueError('give exactly one of "instruction" or "instructions"')
        n = len(self.instruction_list()) * len(self.seed_list())
        limit = get_settings().max_batch_jobs
        if n > limit:
            raise ValueError(f"fans out to {n} jobs; the limit is {limit} per batch")
        return self

    def instruction_list(self) -> list[Instruction]:
        return [self.instruction] if self.instruction is not None else list(self.instructions or [])

    def seed_list(self) -> list[int]:
        if self.seeds is None:
            return [self.options.seed]
        if isinstance(self.seeds, SeedRange):
            return self.seeds.values()
        return list(self.seeds)


class BatchStatus(str, Enum):
    running = "running"  # some job is still queued or running
    finished = "finished"  # every job finished (whatever its status)


class BatchRecord(BaseModel):
    model_config = ConfigDict(extra="ignore")

    id: str
    status: BatchStatus
    created_at: datetime
    finished_at: datetime | None = None
    total: int
    counts: dict[str, int] = Field(description="jobs per status: queued, running, succeeded, failed, canceled")
    job_ids: list[str] = Field(description="in batch_index order")
    instructions: int = Field(description="number of instructions")
    seeds: list[int]
    metadata: dict[str, Any] | None = None
    cancel_requested: bool = False


class UsageRecord(BaseModel):
    """GET /v1/usage: this API key's current usage and its limits (0 = unlimited)."""

    client: str = Field(description="the caller's id (a hash of its API key; '-' without auth)")
    queued: int
    running: int
    sim_seconds_today: float = Field(description="reserved + used simulated seconds this UTC day")
    day: str = Field(description="the UTC day, YYYY-MM-DD")
    resets_in_s: int = Field(description="seconds until the daily counter starts over")
    limits: dict[str, float] = Field(description="max_queued, max_running, sim_seconds_per_day")


def parse_batch_request(data: Any) -> BatchRequest:
    """Validate a raw BatchRequest fully: schema + cross-field checks for the scene
    and every instruction (locations like ["instructions", 1, "actions", 0, "object"])."""
    try:
        req = BatchRequest.model_validate(data)
    except ValidationError as exc:
        raise SceneValidationError(field_errors_from_pydantic(exc)) from None
    except RecursionError:
        raise SceneValidationError([FieldError(loc=[], msg="input nested too deeply", type="too_deep")]) from None
    errors = validate_job(req.scene, None)
    for i, ins in enumerate(req.instruction_list()):
        prefix = ["instruction"] if req.instruction is not None else ["instructions", i]
        errors += [e for e in validate_job(req.scene, ins, prefix_instruction=prefix)
                   if e.loc[:len(prefix)] == prefix]
    if errors:
        raise SceneValidationError(errors)
    return req

# ---------------------------------------------------------------------------
# JSON Schema
# ---------------------------------------------------------------------------


def scene_json_schema() -> dict:
    return Scene.model_json_schema()


def instruction_json_schema() -> dict:
    return Instruction.model_json_schema()


def job_request_json_schema() -> dict:
    return JobRequest.model_json_schema()


__all__ = [
    "Pose", "FurnitureDims", "Furniture", "Box", "MeshPath", "MeshData", "MeshSeat", "MeshObject",
    "SceneObject", "Character", "Bounds", "Scene", "SEATABLE_KINDS",
    "Sit", "GetUp", "WalkTo", "Follow", "Idle", "Action", "Instruction",
    "JobOptions", "WALK_SPEED_RANGE", "WalkStyle", "JobRequest", "JobStatus", "JobRecord", "JobSubmitted",
    "JobList", "JobResult", "RunJob",
    "SeedRange", "BatchRequest", "BatchStatus", "BatchRecord", "UsageRecord", "parse_batch_request",
    "FieldError", "SceneValidationError", "InputError",
    "Footprint", "object_footprint", "footprint_fn", "validate_job", "check_job",
    "parse_job_request", "parse_scene", "field_errors_from_pydantic", "field_error_from_input_error",
    "scene_json_schema", "instruction_json_schema", "job_request_json_schema",
]
