"""Motion clips: what a synthesis job returns.

A clip holds one frame per control step (30 fps; frame 0 is the start state):
time, the user's action index and the expanded step it belongs to, root position
and quaternion (w, x, y, z), the 28 joint angles (qpos[7:]), the 15 bodies' world
positions and quaternions, and the contacts of each frame (which character body
touches what: the floor, an object id, itself). Beside the frames it keeps the
planned and replanned paths, the expanded steps with their labels and the metrics.

Formats: `to_npz_bytes()` (arrays, float32, plus a JSON header under "header"),
`to_json_bytes()` (columnar JSON, floats rounded to 0.1 mm / 1e-5) and
`metrics_json_bytes()`; `from_npz_bytes()` / `from_json_bytes()` read them back.

In the npz, `contacts` is an (n, 3) int32 table of (frame, body, other) with other
>= 0 an index into `objects`, -1 the floor, -2 the character itself, -3 any other
world geometry.
"""
from __future__ import annotations

import io
import json
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from simulation import humanoid as H

CLIP_VERSION = 1
FPS = 1.0 / H.CONTROL_DT
OTHER_FLOOR, OTHER_SELF, OTHER_WORLD = -1, -2, -3
_OTHER_NAMES = {OTHER_FLOOR: "floor", OTHER_SELF: "self", OTHER_WORLD: "world"}
_ARRAYS = ("time", "action_index", "step_index", "root_pos", "root_quat", "joints", "body_pos",
           "body_quat", "contacts")


def _finite_or_none(x: Any) -> Any:
    """JSON-safe numbers: NaN/inf become None (metrics of a diverged run)."""
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, (np.floating,)):
        v = float(x)
        return v if math.isfinite(v) else None
    if isinstance(x, np.integer):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    if isinstance(x, np.ndarray):
        return [_finite_or_none(v) for v in x.tolist()]
    if isinstance(x, dict):
        return {str(k): _finite_or_none(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_finite_or_none(v) for v in x]
    return x


def _json_array(a: np.ndarray, decimals: int) -> str:
    """`a` rounded to `decimals` as JSON nested arrays. Finite values are written
    fixed-point with one %-format over the whole array: they parse to the same floats
    as json.dumps of the rounded array's lists at about a third of its cost (that
    JSON took half as long as the clip's simulation). Non-finite values are nulls."""
    out = np.round(np.asarray(a, dtype=np.float64), decimals)
    if not np.isfinite(out).all():
        return json.dumps(_finite_or_none(out), separators=(",", ":"))
    fmt = f"%.{decimals}f"
    for n in reversed(out.shape):
        fmt = "[" + ",".join([fmt] * n) + "]"
    return fmt % tuple(out.ravel().tolist())


@dataclass
class Clip:
    fps: float
    time: np.ndarray  # (F,)
    action_index: np.ndarray  # (F,) int, the user's action (-1 none)
    step_index: np.ndarray  # (F,) int, the expanded step (-1 none)
    root_pos: np.ndarray  # (F, 3)
    root_quat: np.ndarray  # (F, 4) w, x, y, z
    joints: np.ndarray  # (F, 28)
    body_pos: np.ndarray  # (F, 15, 3)
    body_quat: np.ndarray  # (F, 15, 4)
    contacts: np.ndarray  # (C, 3) int32: frame, body, other
    objects: list[str] = field(default_factory=list)
    actions: list[dict] = field(default_factory=list)  # the user's actions: {index, do, label}
    steps: list[dict] = field(default_factory=list)  # expanded steps: {index, action_index, kind, label, ...}
    paths: list[dict] = field(default_factory=list)  # {step_index, action_index, kind, time, points, trajectory}
    metrics: dict = field(default_factory=dict)
    meta: dict = field(default_factory=dict)

    @property
    def num_frames(self) -> int:
        return int(self.time.shape[0])

    @property
    def qpos(self) -> np.ndarray:
        """(F, 35) generalised coordinates, as MuJoCo's qpos of the character."""
        return np.concatenate([self.root_pos, self.root_quat, self.joints], axis=1)

    def label_of_frame(self, f: int) -> str:
        s = int(self.step_index[f])
        return self.steps[s]["label"] if 0 <= s < len(self.steps) else ""

    def contacts_of_frame(self, f: int) -> list[tuple[str, str]]:
        rows = self.contacts[self.contacts[:, 0] == f]
        return [(H.BODY_NAMES[b], self.other_name(o)) for _, b, o in rows]

    def other_name(self, other: int) -> str:
        other = int(other)
        if other >= 0:
            return self.objects[other] if other < len(self.objects) else f"object#{other}"
        return _OTHER_NAMES.get(other, "world")

    # -- header (everything that is not a frame array) --------------------------------
    def _header(self) -> dict:
        return _finite_or_none({
            "version": CLIP_VERSION,
            "fps": self.fps,
            "num_frames": self.num_frames,
            "body_names": list(H.BODY_NAMES),
            "joint_names": list(H.JOINT_NAMES),
            "objects": list(self.objects),
            "actions": self.actions,
            "steps": self.steps,
            "paths": [{**p, "points": np.asarray(p["points"], float).tolist(),
                       "trajectory": np.asarray(p.get("trajectory", np.zeros((0, 2))), float).tolist()}
                      for p in self.paths],
            "metrics": self.metrics,
            "meta": self.meta,
        })

    # -- npz ----------------------------------------------------------------------------
    def to_npz_bytes(self) -> bytes:
        buf = io.BytesIO()
        np.savez_compressed(
            buf,
            header=np.frombuffer(json.dumps(self._header(), allow_nan=False).encode(), dtype=np.uint8),
            time=self.time.astype(np.float64),
            action_index=self.action_index.astype(np.int16),
            step_index=self.step_index.astype(np.int16),
            root_pos=self.root_pos.astype(np.float32),
            root_quat=self.root_quat.astype(np.float32),
            joints=self.joints.astype(np.float32),
            body_pos=self.body_pos.astype(np.float32),
            body_quat=self.body_quat.astype(np.float32),
            contacts=self.contacts.astype(np.int32).reshape(-1, 3),
        )
        return buf.getvalue()

    @classmethod
    def from_npz_bytes(cls, data: bytes) -> "Clip":
        with np.load(io.BytesIO(data), allow_pickle=False) as z:
            header = json.loads(bytes(z["header"]).decode())
            arrays = {k: z[k] for k in _ARRAYS}
        return cls._from_parts(header, arrays)

    @classmethod
    def _from_parts(cls, header: dict, a: dict) -> "Clip":
        if header.get("version") != CLIP_VERSION:
            raise ValueError(f"clip version {header.get('version')!r}; this code reads {CLIP_VERSION}")
        paths = [{**p, "points": np.asarray(p["points"], float).reshape(-1, 2),
                  "trajectory": np.asarray(p.get("trajectory", []), float).reshape(-1, 2)}
                 for p in header.get("paths", [])]
        return cls(fps=float(header["fps"]), time=np.asarray(a["time"], float),
                   action_index=np.asarray(a["action_index"], np.int64),
                   step_index=np.asarray(a["step_index"], np.int64),
                   root_pos=np.asarray(a["root_pos"], float).reshape(-1, 3),
                   root_quat=np.asarray(a["root_quat"], float).reshape(-1, 4),
                   joints=np.asarray(a["joints"], float).reshape(-1, H.NUM_DOF),
                   body_pos=np.asarray(a["body_pos"], float).reshape(-1, H.NUM_BODIES, 3),
                   body_quat=np.asarray(a["body_quat"], float).reshape(-1, H.NUM_BODIES, 4),
                   contacts=np.asarray(a["contacts"], np.int64).reshape(-1, 3),
                   objects=list(header.get("objects", [])), actions=list(header.get("actions", [])),
                   steps=list(header.get("steps", [])), paths=paths, metrics=dict(header.get("metrics", {})),
                   meta=dict(header.get("meta", {})))

    # -- json ---------------------------------------------------------------------------
    def to_json_bytes(self) -> bytes:
        per_frame: list[list] = [[] for _ in range(self.num_frames)]
        for f, b, o in self.contacts.tolist():
            if 0 <= f < self.num_frames:
                per_frame[f].append([int(b), self.other_name(o)])
        compact = {"separators": (",", ":"), "allow_nan": False}
        frames = {  # written in this order, after the header, as the last key of the document
            "time": _json_array(self.time, 6),
            "action_index": json.dumps(self.action_index.astype(int).tolist(), **compact),
            "step_index": json.dumps(self.step_index.astype(int).tolist(), **compact),
            "root_pos": _json_array(self.root_pos, 4),
            "root_quat": _json_array(self.root_quat, 5),
            "joints": _json_array(self.joints, 5),
            "body_pos": _json_array(self.body_pos, 4),
            "body_quat": _json_array(self.body_quat, 5),
            # per frame: [[body index, "floor" | "self" | object id], ...]
            "contacts": json.dumps(per_frame, **compact),
        }
        header = json.dumps(self._header(), **compact)
        body = ",".join(f'"{k}":{v}' for k, v in frames.items())
        return (header[:-1] + ',"frames":{' + body + "}}").encode()

    @classmethod
    def from_json_bytes(cls, data: bytes) -> "Clip":
        doc = json.loads(data)
        fr = doc["frames"]
        objects = list(doc.get("objects", []))
        index = {name: i for i, name in enumerate(objects)}
        names = {v: k for k, v in _OTHER_NAMES.items()}
        rows = [(f, b, index[o] if o in index else names.get(o, OTHER_WORLD))
                for f, cs in enumerate(fr["contacts"]) for b, o in cs]

        def arr(k):
            return np.array([np.nan if v is None else v for v in np.ravel(np.array(fr[k], dtype=object))],
                            dtype=float)

        n = len(fr["time"])
        a = {"time": arr("time"), "action_index": np.array(fr["action_index"]), "step_index": np.array(fr["step_index"]),
             "root_pos": arr("root_pos").reshape(n, 3), "root_quat": arr("root_quat").reshape(n, 4),
             "joints": arr("joints").reshape(n, H.NUM_DOF), "body_pos": arr("body_pos").reshape(n, H.NUM_BODIES, 3),
             "body_quat": arr("body_quat").reshape(n, H.NUM_BODIES, 4),
             "contacts": np.array(rows, dtype=np.int64).reshape(-1, 3)}
        return cls._from_parts(doc, a)

    def metrics_json_bytes(self) -> bytes:
        return json.dumps(_finite_or_none(self.metrics), indent=2, allow_nan=False).encode() + b"\n"


class ClipRecorder:
    """Collects frames into preallocated arrays (no per-frame allocation beyond the
    contact rows); `finish()` returns the Clip."""

    def __init__(self, capacity: int, objects: list[str]):
        self.capacity = max(int(capacity), 1)
        self.objects = list(objects)
        c = self.capacity
        self.time = np.zeros(c)
        self.action_index = np.full(c, -1, dtype=np.int64)
        self.step_index = np.full(c, -1, dtype=np.int64)
        self.qpos = np.zeros((c, H.QPOS_SIZE))
        self.body_pos = np.zeros((c, H.NUM_BODIES, 3))
        self.body_quat = np.zeros((c, H.NUM_BODIES, 4))
        self._contacts: list[np.ndarray] = []
        self.n = 0

    @property
    def full(self) -> bool:
        return self.n >= self.capacity

    def record(self, t: float, action_index: int, step_index: int, qpos: np.ndarray, xpos: np.ndarray,
               xquat: np.ndarray, contact_pairs: np.ndarray | None = None) -> int:
        """Store one frame: qpos (35,), xpos/xquat (15, 3|4) of the character's bodies,
        contact_pairs (k, 2) int of (body, other). Returns the frame index."""
        i = self.n
        if i >= self.capacity:
            self._grow()
        self.time[i] = t
        self.action_index[i] = action_index
        self.step_index[i] = step_index
        self.qpos[i] = qpos
        self.body_pos[i] = xpos
        self.body_quat[i] = xquat
        if contact_pairs is not None and len(contact_pairs):
            rows = np.empty((len(contact_pairs), 3), dtype=np.int32)
            rows[:, 0] = i
            rows[:, 1:] = contact_pairs
            self._contacts.append(rows)
        self.n = i + 1
        return i

    def _grow(self) -> None:
        extra = self.capacity
        for name in ("time", "action_index", "step_index", "qpos", "body_pos", "body_quat"):
            a = getattr(self, name)
            setattr(self, name, np.concatenate([a, np.zeros((extra,) + a.shape[1:], a.dtype)]))
        self.capacity += extra

    def finish(self, contacts: np.ndarray | None = None, **kw) -> Clip:
        """The clip of the recorded frames; `contacts` (C, 3) of (frame, body, other)
        replaces the rows given to record() (a caller that collects them itself)."""
        n = self.n
        if contacts is None:
            contacts = (np.concatenate(self._contacts) if self._contacts else np.zeros((0, 3), np.int32))
        q = self.qpos[:n]
        return Clip(fps=FPS, time=self.time[:n].copy(), action_index=self.action_index[:n].copy(),
                    step_index=self.step_index[:n].copy(), root_pos=q[:, 0:3].copy(), root_quat=q[:, 3:7].copy(),
                    joints=q[:, 7:].copy(), body_pos=self.body_pos[:n].copy(), body_quat=self.body_quat[:n].copy(),
                    contacts=contacts, objects=self.objects, **kw)


__all__ = ["Clip", "ClipRecorder", "CLIP_VERSION", "FPS", "OTHER_FLOOR", "OTHER_SELF", "OTHER_WORLD"]
