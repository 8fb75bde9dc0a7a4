"""Where a sit policy fails along the sit-down: trials started from sit-clip frames.

    python -m training.analysis.clip_starts --model models/sit.onnx --starts 384

Each start is a frame of the sit clips aligned to a training object (as reference
state init makes them), binned by how long before the clip's pelvis rests on the
seat it lies; per bin: the share that comes within 20 cm of the sit target in
`--seconds`, and the share that falls in that time. A diagnostic for training (the
held-out figures are `interscene eval sit`).
"""
from __future__ import annotations

import argparse
import json

import numpy as np

from simulation import humanoid as H

BINS_S = ((-np.inf, -3.0), (-3.0, -2.0), (-2.0, -1.0), (-1.0, 0.0), (0.0, np.inf))


def clip_start_eval(policy, starts: int = 384, seconds: float = 6.0, seed: int = 3) -> list[dict]:
    from training.env import BatchedEnv
    from training.motion_lib import MotionLibrary
    from training.tasks.sit import SUCCESS_RADIUS, SitTask

    # Half the starts in the last 3 s before the seat (SitTask.lowering_share): the
    # approach is most of a clip, and the turn and lowering are what is in question.
    task = SitTask(clip_init_prob=1.0, iet_steps=None, episode_s=seconds, lowering_share=0.5)
    task.assignment_seed = seed
    env = BatchedEnv(task, MotionLibrary.from_dir(tags=("idle",)), starts)
    rng = np.random.default_rng(seed)
    state = env.initial_state(rng)
    obs = env.observe(state)
    ref = state.task["ref_start"].copy()
    clip = np.searchsorted(task._ref_offset, ref, side="right") - 1
    seated_from = np.array([(task._ref_clips[c].meta or {}).get("phases", {}).get("seated_from", 0) for c in clip])
    before = (ref - task._ref_offset[clip] - seated_from) * H.CONTROL_DT  # < 0: before the seat
    active = np.ones(starts, dtype=bool)
    fell = np.zeros(starts, dtype=bool)
    reached = np.zeros(starts, dtype=bool)
    for _ in range(int(round(seconds / H.CONTROL_DT))):
        state, out = env.step(rng, state, policy(obs))
        obs = out.obs
        ended = out.terminated | out.truncated
        _, _, _, target = task.object_arrays(state.task["obj_index"])
        near = np.linalg.norm(target - state.qpos[:, :3], axis=1) < SUCCESS_RADIUS
        reached |= active & ~ended & near
        fell |= active & out.terminated
        active &= ~ended
    env.close()
    rows = []
    for lo, hi in BINS_S:
        m = (before >= lo) & (before < hi)
        rows.append({"from_s": lo if np.isfinite(lo) else None, "to_s": hi if np.isfinite(hi) else None,
                     "starts": int(m.sum()),
                     "reached": round(float(reached[m].mean()), 3) if m.any() else None,
                     "fell": round(float(fell[m].mean()), 3) if m.any() else None})
    return rows


def main(argv: list[str] | None = None) -> int:
    from worker.policy import open_policy
    from training.evaluate import _model_path

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--model", default=None, help="ONNX file (default: the manifest's sit policy)")
    p.add_argument("--starts", type=int, default=384)
    p.add_argument("--seconds", type=float, default=6.0)
    p.add_argument("--seed", type=int, default=3)
    a = p.parse_args(argv)
    rows = clip_start_eval(open_policy("sit", _model_path("sit", a.model), threads=2), a.starts, a.seconds, a.seed)
    for r in rows:
        span = f"{r['from_s'] if r['from_s'] is not None else '':>5} .. {r['to_s'] if r['to_s'] is not None else '':<5}"
        print(f"start {span} s from seated: {r['starts']:4d} starts, reached {r['reached']}, fell {r['fell']}")
    print(json.dumps(rows))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
