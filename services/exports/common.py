"""What the exporters share: the z-up -> y-up change of axes, the character's local
rotations per frame, scene loading, a clip built from bare qpos, and where the
character is heading at each frame (for the video camera).
"""
from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from simulation import humanoid as H
from simulation.observations import axis_rotation, body_states, mat_to_quat, quat_to_mat

# World and body frames are z up, x forward (the character faces +x at yaw 0),
# y to the character's left. Exports are y up: (x, y, z) -> (x, z, -y), a -90 degree
# turn about x (what Blender does between its own z-up space and glTF's y-up), so
# Blender's BVH and glTF importers, with their default settings, put everything
# back at our own world coordinates.
Z_UP_TO_Y_UP = np.array([[1.0, 0.0, 0.0],
                         [0.0, 0.0, 1.0],
                         [0.0, -1.0, 0.0]])
Y_UP_TO_Z_UP = Z_UP_TO_Y_UP.T

EXPORT_FORMATS = ("bvh", "glb", "mp4")
CLIP_FORMATS = ("npz", "json")
FORMATS = CLIP_FORMATS + EXPORT_FORMATS
MEDIA_TYPES = {"npz": "application/octet-stream", "json": "application/json", "bvh": "application/octet-stream",
               "glb": "model/gltf-binary", "mp4": "video/mp4"}


class ExportError(Exception):
    """An export could not be made (bad options, missing encoder, unreadable clip)."""


def to_y_up(v: np.ndarray) -> np.ndarray:
    """Points or vectors (..., 3) from our z-up frame into the y-up export frame."""
    return np.asarray(v, dtype=np.float64) @ Z_UP_TO_Y_UP.T


def quat_to_y_up(q_wxyz: np.ndarray) -> np.ndarray:
    """A rotation (w, x, y, z) expressed in the y-up frame, as glTF's (x, y, z, w).

    Conjugating by a proper rotation C keeps the angle and turns the axis:
    C R C^T has quaternion (w, C v)."""
    q = np.asarray(q_wxyz, dtype=np.float64)
    v = q[..., 1:] @ Z_UP_TO_Y_UP.T
    return np.concatenate([v, q[..., :1]], axis=-1)


def body_joint_axes(bi: int) -> list[int]:
    return [j.axis for j in H.BODIES[bi].joints]


def local_euler_xyz(clip) -> np.ndarray:
    """(F, 15, 3) hinge angles per body as (a, b, c) of Rx(a) Ry(b) Rz(c), radians;
    zeros for missing hinges (1-DoF knees/elbows turn about y only, hands have none).
    Row 0 (the root) is left zero: its rotation is the free joint's quaternion."""
    f = clip.num_frames
    out = np.zeros((f, H.NUM_BODIES, 3))
    start = 0
    for bi, b in enumerate(H.BODIES):
        axes = [j.axis for j in b.joints]
        if axes != sorted(axes) or len(set(axes)) != len(axes):
            raise ExportError(f"body {b.name}: hinges must be a subsequence of x, y, z, got {axes}")
        for k, ax in enumerate(axes):
            out[:, bi, ax] = clip.joints[:, start + k]
        start += len(axes)
    return out


def local_rotations(clip) -> np.ndarray:
    """(F, 15, 3, 3) rotation of each body in its parent's frame (the root: in the world)."""
    f = clip.num_frames
    rots = np.empty((f, H.NUM_BODIES, 3, 3))
    rots[:, 0] = quat_to_mat(_unit_quats(clip.root_quat))
    start = 0
    for bi, b in enumerate(H.BODIES):
        if bi == 0:
            start += len(b.joints)
            continue
        r = np.broadcast_to(np.eye(3), (f, 3, 3)).copy()
        for k, j in enumerate(b.joints):
            r = r @ axis_rotation(j.axis, clip.joints[:, start + k])
        rots[:, bi] = r
        start += len(b.joints)
    return rots


def forward_kinematics(root_pos: np.ndarray, local_rot: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World positions (F, 15, 3) and rotations (F, 15, 3, 3) from local rotations."""
    f = root_pos.shape[0]
    pos = np.empty((f, H.NUM_BODIES, 3))
    rot = np.empty((f, H.NUM_BODIES, 3, 3))
    pos[:, 0] = root_pos
    rot[:, 0] = local_rot[:, 0]
    for bi in range(1, H.NUM_BODIES):
        p = H.BODY_PARENTS[bi]
        pos[:, bi] = pos[:, p] + rot[:, p] @ H.BODY_OFFSETS[bi]
        rot[:, bi] = rot[:, p] @ local_rot[:, bi]
    return pos, rot


def _unit_quats(q: np.ndarray) -> np.ndarray:
    q = np.asarray(q, dtype=np.float64)
    n = np.linalg.norm(q, axis=-1, keepdims=True)
    bad = ~np.isfinite(n) | (n < 1e-9)
    q = np.where(bad, np.array([1.0, 0.0, 0.0, 0.0]), q / np.where(bad, 1.0, n))
    return q


def continuous_quats(q: np.ndarray, axis: int = 0) -> np.ndarray:
    """Flip signs along `axis` (frames) so consecutive quaternions lie in one
    hemisphere: linear interpolation between keys then takes the short way."""
    q = np.moveaxis(np.array(q, dtype=np.float64), axis, 0)
    for i in range(1, q.shape[0]):
        d = (q[i] * q[i - 1]).sum(-1, keepdims=True)
        q[i] = np.where(d < 0, -q[i], q[i])
    return np.moveaxis(q, 0, axis)


def check_clip(clip):
    """The clip up to its first frame with a non-finite number (a diverged run's
    partial clip ends with one); ExportError when no frame is left."""
    if clip.num_frames < 1:
        raise ExportError("the clip has no frames")
    ok = np.ones(clip.num_frames, dtype=bool)
    for name in ("root_pos", "root_quat", "joints"):
        a = np.asarray(getattr(clip, name), dtype=np.float64)
        ok &= np.isfinite(a.reshape(a.shape[0], -1)).all(axis=1)
    if ok.all():
        return clip
    n = int(np.argmin(ok))
    if n == 0:
        raise ExportError("the clip's first frame is not finite")
    return truncate_clip(clip, n)


def truncate_clip(clip, n: int):
    """The first n frames of a clip."""
    import dataclasses

    per_frame = ("time", "action_index", "step_index", "root_pos", "root_quat", "joints", "body_pos", "body_quat")
    kw = {k: np.asarray(getattr(clip, k))[:n].copy() for k in per_frame}
    c = np.asarray(clip.contacts).reshape(-1, 3)
    kw["contacts"] = c[c[:, 0] < n].copy()
    return dataclasses.replace(clip, **kw)


def frame_times(clip) -> np.ndarray:
    """Key times in seconds from 0: the clip's own times when they increase strictly,
    else frame / fps."""
    t = np.asarray(clip.time, dtype=np.float64)
    if t.shape[0] == clip.num_frames and np.isfinite(t).all() and (t.shape[0] < 2 or (np.diff(t) > 0).all()):
        return t - t[0]
    return np.arange(clip.num_frames) / float(clip.fps)


def clip_from_qpos(qpos: np.ndarray, fps: float = 30.0, **fields: Any):
    """A Clip of bare generalised coordinates (T, 35) (a reference motion, a test
    motion): body poses by forward kinematics, no contacts; `fields` (steps, paths,
    actions, objects, meta, action_index, step_index) pass on to the Clip."""
    from simulation.clip import Clip

    q = np.atleast_2d(np.asarray(qpos, dtype=np.float64))
    n = q.shape[0]
    bs = body_states(q, np.zeros((n, H.QVEL_SIZE)))
    kw = {"action_index": np.full(n, -1, np.int64), "step_index": np.full(n, -1, np.int64)}
    kw.update(fields)
    return Clip(fps=float(fps), time=np.arange(n) / float(fps), root_pos=q[:, 0:3].copy(),
                root_quat=q[:, 3:7].copy(), joints=q[:, 7:].copy(), body_pos=bs.pos,
                body_quat=mat_to_quat(bs.rot), contacts=np.zeros((0, 3), np.int64), **kw)


def load_scene(scene: Any):
    """A services.schemas.Scene from a Scene, a dict, JSON text/bytes or a path; None stays None."""
    if scene is None:
        return None
    from services.schemas import Scene

    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, (str, Path)) and not str(scene).lstrip().startswith("{"):
        scene = json.loads(Path(scene).read_text())
    elif isinstance(scene, (str, bytes, bytearray)):
        scene = json.loads(scene)
    if isinstance(scene, dict) and "scene" in scene and "objects" not in scene:
        scene = scene["scene"]  # a whole job request
    return Scene.model_validate(scene)


def load_clip(data: bytes | str | Path):
    """A Clip from npz or JSON bytes, or a file of either."""
    from simulation.clip import Clip

    if isinstance(data, (str, Path)):
        data = Path(data).read_bytes()
    data = bytes(data)
    if data[:2] == b"PK":
        return Clip.from_npz_bytes(data)
    return Clip.from_json_bytes(data)


# ---------------------------------------------------------------------------
# What the character is going for at each frame (video camera, markers)
# ---------------------------------------------------------------------------


def step_targets(clip, scene_model=None) -> tuple[np.ndarray, list]:
    """Per frame the current step's target (F, 3), NaN where there is none, and per
    frame the index into clip.paths of the path being walked (-1 none).

    A walk or follow goes to the end of its latest (re)planned path; sit, get-up and
    seated idle steps go for their object's seat (with a scene model)."""
    f = clip.num_frames
    t = frame_times(clip)
    target = np.full((f, 3), np.nan)
    path_of = np.full(f, -1, np.int64)
    by_step: dict[int, list[tuple[float, int]]] = {}
    for pi, p in enumerate(clip.paths):
        s = p.get("step_index")
        if s is None:
            continue
        by_step.setdefault(int(s), []).append((-math.inf if p.get("time") is None else float(p["time"]), pi))
    for lst in by_step.values():
        lst.sort()
    steps = {int(s.get("index", i)): s for i, s in enumerate(clip.steps)}
    for k in range(f):
        si = int(clip.step_index[k])
        if si < 0:
            continue
        cands = by_step.get(si)
        if cands:
            chosen = cands[0][1]
            for tp, pi in cands:
                if tp <= t[k] + 1e-9:
                    chosen = pi
            pts = np.asarray(clip.paths[chosen].get("points", []), float).reshape(-1, 2)
            if len(pts):
                target[k] = (pts[-1, 0], pts[-1, 1], 0.0)
                path_of[k] = chosen
                continue
        step = steps.get(si)
        obj = step.get("object") if step else None
        if obj and scene_model is not None and obj in scene_model.objects:
            info = scene_model.objects[obj]
            c = info.seat.center if info.seat is not None else info.bbox_corners.mean(axis=0)
            target[k] = c
    return target, path_of


__all__ = ["Z_UP_TO_Y_UP", "Y_UP_TO_Z_UP", "EXPORT_FORMATS", "CLIP_FORMATS", "FORMATS", "MEDIA_TYPES", "ExportError",
           "to_y_up", "quat_to_y_up", "local_euler_xyz", "local_rotations", "forward_kinematics",
           "continuous_quats", "check_clip", "truncate_clip", "frame_times", "clip_from_qpos", "load_scene", "load_clip",
           "step_targets"]
