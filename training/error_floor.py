"""The sit error a policy would have if it ended exactly as its reference clips do.

`python -m training.error_floor`: on each held-out test object, the final seated
root of every sit clip that fits the seat (aligned to it as for reference state
init, `training.tasks.sit.aligned_clips`) against the eval's target, 10 cm above
the seat-top centre. The thighs (capsules of radius 5.5 cm through the hips) hold
a seated pelvis 4.5-8.7 cm above the seat top, lower on low seats, where they rise
towards the knees; a shallow clip aligned to a deep seat also leaves the pelvis
ahead of its centre. So part of `interscene eval sit`'s error_mm is in the
reference poses themselves, whatever the policy does.
"""
from __future__ import annotations

import argparse
import json

import numpy as np


def clip_error_floor(objects_per_kind: int = 10, split: str = "test") -> dict:
    """{kind: {error_mm, along_facing_mm, up_mm}} and "all" (mean over objects,
    each object the mean of its fitting clips; along +: ahead of the target)."""
    from training.tasks.sit import SitTask, aligned_clips, seated_frames

    task = SitTask(split=split, objects_per_kind=objects_per_kind, clip_init_prob=0.0)
    rows: dict[str, list[tuple[float, float, float]]] = {}
    for obj in task.objects:
        facing = np.asarray(obj.furniture.seat.facing)
        ends = [q[seated_frames(m)][-1, :3] - obj.target
                for m, q, _v in aligned_clips(task.clips, obj.furniture.seat) if seated_frames(m).any()]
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
    args = p.parse_args(argv)
    print(json.dumps(clip_error_floor(args.objects_per_kind, args.split)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
