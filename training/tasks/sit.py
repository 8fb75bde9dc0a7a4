"""InterCon's sit task: reach a seat from 1-5 m away and sit on it.

Each env holds one training object (a procedural chair, stool or sofa from the
train split) at the world origin; the character starts 1-5 m away at a random
heading (equivalent to randomising the object's pose, since every observation is in
the character's heading frame). Reward (the paper's): 0.7 r_near + 0.3 r_far while
the root is farther than sqrt(0.5) m from the object, 0.7 r_near + 0.3 when nearer;
r_far = exp(-2 (1.5 - d.v_root)_+^2), r_near = exp(-10 ||target - x_root||^2), the
target 10 cm above the seat-top centre. Interaction early termination (IET) ends an
episode once the root has spent `iet_steps` steps within 20 cm of the target.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from services import furniture as F
from services import humanoid as H
from services import observations as O
from training.tasks.common import HEAD, PELVIS, place_states

SUCCESS_RADIUS = 0.2
TARGET_SPEED = 1.5
SLOTS = {"box": 14, "cylinder": 6}  # fixed geom slots: every env model has one size signature


def furniture_geoms_xml(furniture: F.Furniture, prefix: str = "obj:seat") -> str:
    """The object's parts as static world geoms, padded to the fixed slot counts with
    disabled geoms far below the floor."""
    used = {"box": 0, "cylinder": 0}
    lines = []
    for part in furniture.parts:
        g = part.mjcf()
        used[g["type"]] += 1
        if used[g["type"]] > SLOTS[g["type"]]:
            raise ValueError(f"{furniture.kind} has more {g['type']} parts than slots")
        lines.append(
            f'<geom name="{prefix}:{part.name}" type="{g["type"]}" '
            f'size="{" ".join(f"{v:.5f}" for v in g["size"])}" '
            f'pos="{" ".join(f"{v:.5f}" for v in g["pos"])}" quat="{" ".join(f"{v:.6f}" for v in g["quat"])}" '
            f'rgba="0.45 0.33 0.22 1" condim="3" friction="1 0.005 0.0001"/>')
    for kind, count in SLOTS.items():
        for i in range(used[kind], count):
            size = "0.01 0.01 0.01" if kind == "box" else "0.01 0.01"
            lines.append(f'<geom name="{prefix}:pad_{kind}{i}" type="{kind}" size="{size}" '
                         f'pos="0 0 -5" contype="0" conaffinity="0" rgba="0 0 0 0"/>')
    return "\n    ".join(lines)


@dataclass(frozen=True)
class SeatObject:
    furniture: F.Furniture
    position: np.ndarray  # object frame origin in the world (floor under the seat centre)
    yaw: float  # radians
    bbox_corners: np.ndarray  # (8, 3) world
    target: np.ndarray  # (3,) sit target, 10 cm above the seat-top centre

    @staticmethod
    def at_origin(furniture: F.Furniture) -> "SeatObject":
        return SeatObject(furniture, np.zeros(3), 0.0, furniture.bounding_box_corners(),
                          np.asarray(furniture.seat.sit_target(), dtype=float))


@dataclass
class SitTask:
    episode_s: float = 10.0
    iet_steps: int | None = 30  # None: no interaction early termination
    objects_per_kind: int = 30
    split: str = "train"
    start_distance: tuple[float, float] = (1.0, 5.0)
    goal_dim: int = O.OBJECT_GOAL_DIM
    objects: list[SeatObject] = field(default_factory=list)

    def __post_init__(self):
        if not self.objects:
            samples = [s for kind in F.KINDS
                       for s in F.furniture_split(self.split, self.objects_per_kind, kind=kind)]
            self.objects = [SeatObject.at_origin(s.build()) for s in samples]

    @property
    def episode_steps(self) -> int:
        return int(round(self.episode_s / H.CONTROL_DT))

    def build_models(self, num_envs: int):
        import mujoco

        models = [mujoco.MjModel.from_xml_string(H.humanoid_mjcf(furniture_geoms_xml(o.furniture)))
                  for o in self.objects]
        return [models[i % len(models)] for i in range(num_envs)]

    def object_arrays(self, index: np.ndarray):
        objs = [self.objects[i] for i in index]
        return (np.stack([o.position for o in objs]), np.array([o.yaw for o in objs]),
                np.stack([o.bbox_corners for o in objs]), np.stack([o.target for o in objs]))

    def reset(self, rng, env_ids, motion_lib):
        n = len(env_ids)
        obj_index = np.asarray(env_ids) % len(self.objects)
        qpos, qvel = motion_lib.sample_states(rng, n)
        dist = rng.uniform(*self.start_distance, n)
        bearing = rng.uniform(-np.pi, np.pi, n)
        obj_pos, *_ = self.object_arrays(obj_index)
        xy = obj_pos[:, :2] + dist[:, None] * np.stack([np.cos(bearing), np.sin(bearing)], 1)
        # Turn the reference frame to a random heading about its own root.
        from services.observations import body_states, heading_yaw

        yaw_now = heading_yaw(body_states(qpos, qvel).rot[:, 0])
        qpos, qvel = place_states(qpos, qvel, xy, rng.uniform(-np.pi, np.pi, n) - yaw_now)
        return qpos, qvel, {"obj_index": obj_index, "near_steps": np.zeros(n, dtype=np.int64)}

    def goal(self, task, bs, steps):
        pos, yaw, corners, target = self.object_arrays(task["obj_index"])
        return O.object_goal(bs, pos, yaw, corners, target)

    def amp_condition(self, task, bs):
        """The discriminator also sees the object (features without the target)."""
        return self.goal(task, bs, None)[:, :O.OBJECT_FEATURE_DIM]

    def evaluate(self, task, bs, steps):
        pos, _, _, target = self.object_arrays(task["obj_index"])
        root = bs.pos[:, PELVIS]
        to_obj = pos[:, :2] - root[:, :2]
        d_obj = np.linalg.norm(to_obj, axis=1)
        direction = to_obj / np.maximum(d_obj, 1e-6)[:, None]
        speed_toward = np.sum(direction * bs.linvel[:, PELVIS, :2], axis=1)
        r_far = np.exp(-2.0 * np.maximum(TARGET_SPEED - speed_toward, 0.0) ** 2)
        err = np.linalg.norm(target - root, axis=1)
        r_near = np.exp(-10.0 * err ** 2)
        reward = np.where(d_obj ** 2 > 0.5, 0.7 * r_near + 0.3 * r_far, 0.7 * r_near + 0.3)
        success = err < SUCCESS_RADIUS
        task["near_steps"] += success
        trunc = (task["near_steps"] >= self.iet_steps) if self.iet_steps else np.zeros_like(success)
        return reward, success, np.zeros_like(success), trunc

    def fallen(self, bs):
        return (bs.pos[:, HEAD, 2] < 0.6) | (bs.pos[:, PELVIS, 2] < 0.2)
