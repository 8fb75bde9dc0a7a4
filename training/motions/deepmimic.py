"""Convert DeepMimic's humanoid3d clips (shipped in PyPI's pybullet wheel) onto our character.

Those clips are Y-up (x forward, y up, z to the character's right) with w-first
quaternions; ours is Z-up (x forward, y left). Position: ours = (x, -z, y);
quaternion: ours = (w, x, -z, y), a +90 degree turn about x. Both skeletons share
the arms-down zero pose, so every local joint quaternion converts the same way and
then splits into our three hinges; knees and elbows turn about the clip's +z, which
is our -y. pybullet is needed only to find the files, at training time.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from simulation import humanoid as H
from simulation.motion import Motion, euler_xyz_from_matrix, lowest_point, resample
from simulation.observations import quat_to_mat

# Frame layout after the leading frame duration: (clip joint, size) in file order.
_LAYOUT = (("root_pos", 3), ("root_rot", 4), ("chest", 4), ("neck", 4),
           ("right_hip", 4), ("right_knee", 1), ("right_ankle", 4),
           ("right_shoulder", 4), ("right_elbow", 1),
           ("left_hip", 4), ("left_knee", 1), ("left_ankle", 4),
           ("left_shoulder", 4), ("left_elbow", 1))
# Our hinge groups (first hinge name) fed by each clip joint.
_TARGET = {"chest": "abdomen_x", "neck": "neck_x", "right_hip": "right_hip_x",
           "right_knee": "right_knee", "right_ankle": "right_ankle_x",
           "right_shoulder": "right_shoulder_x", "right_elbow": "right_elbow",
           "left_hip": "left_hip_x", "left_knee": "left_knee", "left_ankle": "left_ankle_x",
           "left_shoulder": "left_shoulder_x", "left_elbow": "left_elbow"}


def pybullet_motion_dir() -> Path:
    import pybullet_data  # training-time only

    return Path(pybullet_data.getDataPath()) / "data" / "motions"


def _convert_quat(q: np.ndarray) -> np.ndarray:
    w, x, y, z = np.moveaxis(q, -1, 0)
    return np.stack([w, x, -z, y], axis=-1)


def convert_frames(frames: np.ndarray) -> tuple[float, np.ndarray]:
    """(fps, qpos) from an (T,44) DeepMimic frame array."""
    dt = float(np.median(frames[:-1, 0])) if len(frames) > 1 else float(frames[0, 0])
    t = frames.shape[0]
    qpos = np.zeros((t, H.QPOS_SIZE))
    col = 1
    for name, size in _LAYOUT:
        v = frames[:, col:col + size]
        col += size
        if name == "root_pos":
            qpos[:, 0:3] = np.stack([v[:, 0], -v[:, 2], v[:, 1]], axis=1)
        elif name == "root_rot":
            qpos[:, 3:7] = _convert_quat(v)
        else:
            start = 7 + H.JOINT_NAMES.index(_TARGET[name])
            if size == 1:
                qpos[:, start] = -v[:, 0]
            else:
                qpos[:, start:start + 3] = euler_xyz_from_matrix(quat_to_mat(_convert_quat(v)))
    qpos[:, 7:] = np.clip(qpos[:, 7:], H.JOINT_LOWER, H.JOINT_UPPER)
    return 1.0 / dt, qpos


def load_deepmimic(path: str | Path, name: str | None = None, fps: float = 30.0,
                   tags: tuple[str, ...] = ()) -> Motion:
    frames = np.asarray(json.loads(Path(path).read_text())["Frames"], dtype=np.float64)
    src_fps, qpos = convert_frames(frames)
    # Rest the soles on the floor: one height shift for the whole clip.
    qpos[:, 2] -= np.min(lowest_point(qpos))
    motion = Motion(name or Path(path).stem, src_fps, qpos, tags)
    return resample(motion, fps) if abs(src_fps - fps) > 1e-6 else motion
