"""The sit error a policy would have if it ended exactly as its reference clips do.

`python -m training.analysis.error_floor`: on each held-out test object, the final seated
root of every sit clip that fits the seat (aligned to it as for reference state
init, `training.tasks.sit.aligned_clips`) against the eval's target, 5 cm above
the seat-top centre (10 cm to session 23). The thighs (capsules of radius 5.5 cm through the hips) hold
a seated pelvis 4.5-8.7 cm above the seat top, lower on low seats, where they rise
towards the knees; a shallow clip aligned to a deep seat also leaves the pelvis
ahead of its centre. So part of `interscene eval sit`'s error_mm is in the
reference poses themselves, whatever the policy does.

`--physical`: the same final seated frames held for 3 s by their own PD targets in
MuJoCo (with the object, no policy), measured where the root comes to rest: what
those poses give in physics, not as drawn, and so the floor a policy that copies
them meets.
"""
from __future__ import annotations

import argparse
import json

import numpy as np


HOLD_S = 3.0  # --physical: how long each final seated frame is held by its PD targets


def object_model(obj):
    """The character with `obj`'s furniture, as the sit task builds it."""
    import mujoco

    from simulation import humanoid as H
    from training.tasks.sit import furniture_geoms_xml

    return mujoco.MjModel.from_xml_string(H.humanoid_mjcf(furniture_geoms_xml(obj.furniture)))


def held_root(model, qpos: np.ndarray, seconds: float = HOLD_S) -> np.ndarray:
    """Where the root of pose `qpos` comes to rest on `model`'s object (`object_model`)
    when the pose is held, from rest, by its own joint angles as PD targets."""
    import mujoco

    from simulation import humanoid as H

    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    data.ctrl[:] = qpos[7:]  # position actuators: the targets are the joint angles
    for _ in range(int(round(seconds / H.PHYSICS_DT))):
        mujoco.mj_step(model, data)
    return data.qpos[:3].copy()


def clip_error_floor(objects_per_kind: int = 10, split: str = "test", physical: bool = False) -> dict:
    """{kind: {error_mm, along_facing_mm, up_mm}} and "all" (mean over objects,
    each object the mean of its fitting clips; along +: ahead of the target).
    `physical`: the final frames' roots after `held_root`, not as drawn."""
    from training.tasks.sit import SitTask, aligned_clips, seated_frames

    task = SitTask(split=split, objects_per_kind=objects_per_kind, clip_init_prob=0.0)
    rows: dict[str, list[tuple[float, float, float]]] = {}
    for obj in task.objects:
        facing = np.asarray(obj.seat.facing)
        finals = [q[seated_frames(m)][-1]
                  for m, q, _v in aligned_clips(task.clips, obj.seat) if seated_frames(m).any()]
        model = object_model(obj) if physical else None
        ends = [(held_root(model, q) if physical else q[:3]) - obj.target for q in finals]
        off = np.array(ends)
        rows.setdefault(obj.furniture.kind, []).append(
            (float(np.linalg.norm(off, axis=1).mean()), float((off[:, :2] @ facing).mean()),
             float(off[:, 2].mean())))
    rows["all"] = [r for kind in list(rows) for r in rows[kind]]
    return {kind: {"objects": len(r), "error_mm": round(1000 * float(np.mean([e for e, _, _ in r])), 1),
                   "along_facing_mm": round(1000 * float(np.mean([a for _, a, _ in r])), 1),
                   "up_mm": round(1000 * float(np.mean([u for _, _, u in r])), 1)}
            for kind, r in rows.items()}


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--objects-per-kind", type=int, default=10, help="the eval's test objects: 10")
    p.add_argument("--split", default="test")
    p.add_argument("--physical", action="store_true",
                   help=f"hold each final seated frame by its PD targets for {HOLD_S:g} s in MuJoCo first")
    args = p.parse_args(argv)
    print(json.dumps(clip_error_floor(args.objects_per_kind, args.split, args.physical)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
