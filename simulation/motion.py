"""Motion clips of the character: the format shared by reference motions, importers and
synthesized output.

A clip is (fps, qpos (T,35)): root position, root quaternion (w,x,y,z), 28 hinge
angles in `simulation.humanoid.JOINT_NAMES` order. Velocities are derived, never stored,
so a clip cannot disagree with itself.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from simulation import humanoid as H
from simulation.observations import mat_to_quat, quat_to_mat


@dataclass
class Motion:
    name: str
    fps: float
    qpos: np.ndarray  # (T, 35)
    tags: tuple[str, ...] = field(default_factory=tuple)
    # Optional JSON-serialisable extras (e.g. the seat a sit clip was made for);
    # stored as one JSON string in the npz, absent in older files.
    meta: dict = field(default_factory=dict)

    @property
    def num_frames(self) -> int:
        return self.qpos.shape[0]

    @property
    def duration(self) -> float:
        return (self.num_frames - 1) / self.fps

    def qvel(self) -> np.ndarray:
        return qpos_to_qvel(self.qpos, self.fps)

    def save(self, path: str | Path) -> None:
        extra = {"meta": np.array(json.dumps(self.meta, sort_keys=True))} if self.meta else {}
        np.savez_compressed(path, name=self.name, fps=self.fps, qpos=self.qpos.astype(np.float32),
                            tags=np.array(self.tags, dtype=object) if self.tags else np.array([]),
                            **extra)

    @staticmethod
    def load(path: str | Path) -> "Motion":
        with np.load(path, allow_pickle=True) as z:
            tags = tuple(str(t) for t in z["tags"]) if "tags" in z else ()
            meta = json.loads(str(z["meta"])) if "meta" in z else {}
            return Motion(str(z["name"]), float(z["fps"]), z["qpos"].astype(np.float64), tags, meta)


def quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    aw, ax, ay, az = np.moveaxis(a, -1, 0)
    bw, bx, by, bz = np.moveaxis(b, -1, 0)
    return np.stack([
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ], axis=-1)


def quat_conj(q: np.ndarray) -> np.ndarray:
    return q * np.array([1.0, -1.0, -1.0, -1.0])


def quat_to_rotvec(q: np.ndarray) -> np.ndarray:
    q = q * np.where(q[..., :1] < 0, -1.0, 1.0)
    s = np.linalg.norm(q[..., 1:], axis=-1, keepdims=True)
    angle = 2.0 * np.arctan2(s, q[..., :1])
    return q[..., 1:] * np.where(s > 1e-9, angle / np.maximum(s, 1e-12), 2.0)


def qpos_to_qvel(qpos: np.ndarray, fps: float) -> np.ndarray:
    """Velocities by central differences (one-sided at the ends), MuJoCo's convention:
    free-joint linear velocity in the world frame, angular velocity in the root frame."""
    t = qpos.shape[0]
    qvel = np.zeros((t, H.QVEL_SIZE))
    if t < 2:
        return qvel
    idx_next = np.minimum(np.arange(t) + 1, t - 1)
    idx_prev = np.maximum(np.arange(t) - 1, 0)
    span = (idx_next - idx_prev)[:, None] / fps
    qvel[:, 0:3] = (qpos[idx_next, 0:3] - qpos[idx_prev, 0:3]) / span
    dq = quat_mul(quat_conj(qpos[idx_prev, 3:7]), qpos[idx_next, 3:7])  # in the root frame
    qvel[:, 3:6] = quat_to_rotvec(dq) / span
    qvel[:, 6:] = (qpos[idx_next, 7:] - qpos[idx_prev, 7:]) / span
    return qvel


def euler_xyz_from_matrix(r: np.ndarray) -> np.ndarray:
    """Split R = Rx(a) Ry(b) Rz(c) into (a, b, c), the order of a body's three hinges."""
    b = np.arcsin(np.clip(r[..., 0, 2], -1.0, 1.0))
    a = np.arctan2(-r[..., 1, 2], r[..., 2, 2])
    c = np.arctan2(-r[..., 0, 1], r[..., 0, 0])
    return np.stack([a, b, c], axis=-1)


def lowest_point(qpos: np.ndarray) -> np.ndarray:
    """Height of the lowest foot-box corner per frame (the soles touch the floor)."""
    from simulation.observations import body_states

    bs = body_states(qpos, np.zeros((qpos.shape[0], H.QVEL_SIZE)))
    low = np.full(qpos.shape[0], np.inf)
    for fid in H.FOOT_BODY_IDS:
        g = H.BODIES[fid].geoms[0]
        corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)])
        local = np.array(g.pos) + corners * np.array(g.size)
        world = bs.pos[:, fid, None] + np.einsum("nij,kj->nki", bs.rot[:, fid], local)
        low = np.minimum(low, world[..., 2].min(axis=1))
    return low


def resample(motion: Motion, fps: float, time_scale: float = 1.0, name: str | None = None) -> Motion:
    """Resample a clip at `fps`, optionally played `time_scale` times slower (> 1) or faster.

    Root positions and joint angles interpolate linearly; the root quaternion by slerp.
    """
    src_t = np.arange(motion.num_frames) / motion.fps * time_scale
    dst_t = np.arange(0.0, src_t[-1] + 1e-9, 1.0 / fps)
    q = np.empty((len(dst_t), H.QPOS_SIZE))
    for k in (0, 1, 2, *range(7, H.QPOS_SIZE)):
        q[:, k] = np.interp(dst_t, src_t, motion.qpos[:, k])
    i = np.clip(np.searchsorted(src_t, dst_t, side="right") - 1, 0, motion.num_frames - 2)
    u = ((dst_t - src_t[i]) / (src_t[i + 1] - src_t[i]))[:, None]
    q0, q1 = motion.qpos[i, 3:7], motion.qpos[i + 1, 3:7]
    q1 = q1 * np.where(np.sum(q0 * q1, -1, keepdims=True) < 0, -1.0, 1.0)
    rel = quat_to_rotvec(quat_mul(quat_conj(q0), q1)) * u
    ang = np.linalg.norm(rel, axis=-1, keepdims=True)
    half = np.concatenate([np.cos(ang / 2), rel * np.where(ang > 1e-9, np.sin(ang / 2) / np.maximum(ang, 1e-12), 0.5)], -1)
    q[:, 3:7] = quat_mul(q0, half)
    return Motion(name or motion.name, fps, q, motion.tags, dict(motion.meta))


__all__ = ["Motion", "qpos_to_qvel", "euler_xyz_from_matrix", "lowest_point", "resample",
           "quat_mul", "quat_conj", "quat_to_rotvec", "mat_to_quat", "quat_to_mat"]
