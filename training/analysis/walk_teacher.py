"""The sit policy's walk teacher acting alone: how it walks to the held-out seats.

    python -m training.analysis.walk_teacher [--checkpoint training/runs/follow_noise/checkpoint.pt]
        [--trials 128] [--seed 11] [--speed 1.5] [--min-distance 1.5] [--seconds 6] [--json]

`ppo.teacher_weight` regresses the sit actor onto a follow actor's actions on the
path SitTask.teacher_goal draws (down the reward's route toward the seat, speeding
up at follow's acceleration). Here that follow actor drives the sit eval's held-out
trials (1-5 m from a test object, route reward and route field on, as the sit
recipe trains) for as long as the teacher applies: on foot with more than
`teacher_min_distance` of walk left. Reported: the share of trials that got within
that distance (plus 0.1 m), falls, and the motion-quality figures of those frames,
the skating ratio the sit policy's own walk would get if it walked as its teacher.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np

DEFAULT_TEACHER = Path(__file__).resolve().parents[1] / "runs" / "follow_noise" / "checkpoint.pt"


def teacher_walks(checkpoint: Path, trials: int, seed: int, speed: float, seconds: float,
                  min_distance: float | None = None) -> dict:
    """`min_distance`: SitTask.teacher_min_distance, the task's default when None."""
    import torch

    from simulation import humanoid as H
    from simulation import observations as O
    from simulation.motion_quality import motion_quality
    from training.evaluate import EVAL_SEED_OFFSET, TrialRecorder, _start_trials
    from training.ppo_amp import load_actor
    from training.tasks.sit import TEST_OBJECTS_PER_KIND, SitTask

    teacher = load_actor(checkpoint)
    task = SitTask(split="test", objects_per_kind=TEST_OBJECTS_PER_KIND, iet_steps=None, clip_init_prob=0.0,
                   episode_s=seconds + 1.0, route_reward=True, route_field=True, teacher_speed=speed,
                   **({} if min_distance is None else {"teacher_min_distance": min_distance}))
    task.assignment_seed = EVAL_SEED_OFFSET + seed
    env, state, _, rng, steps = _start_trials(task, trials, seed, seconds)
    recorder = TrialRecorder(state.qpos, steps)
    active = np.ones(trials, dtype=bool)
    fell = np.zeros(trials, dtype=bool)
    closest = np.full(trials, np.inf)
    for _ in range(steps):
        bs = O.body_states(state.qpos, state.qvel)
        goal, applies = task.teacher_goal(state.task, bs)
        pos = task.object_arrays(state.task["obj_index"])[0]
        _, walk_left = task.walk_route(state.task["obj_index"], bs.pos[:, 0, :2], pos[:, :2])
        closest[active] = np.minimum(closest[active], walk_left[active])
        active &= applies  # the teacher's part ends here
        obs = torch.as_tensor(np.concatenate([O.character_state(bs), goal], axis=1), dtype=torch.float32)
        with torch.no_grad():
            action = teacher(obs).numpy()
        state, out = env.step(rng, state, action)
        fell |= active & out.terminated
        active &= ~(out.terminated | out.truncated)
        recorder.add(state.qpos, active)
        if not active.any():
            break
    env.close()
    return {"trials": trials, "teacher_speed_mps": speed, "teacher_min_distance_m": task.teacher_min_distance,
            "reached": round(float((closest <= task.teacher_min_distance + 0.1).mean()), 4),
            "fall_rate": round(float(fell.mean()), 4),
            "motion": motion_quality(recorder.sequences(), H.CONTROL_DT, walking=True)}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--checkpoint", type=Path, default=DEFAULT_TEACHER, help="the follow run's checkpoint")
    p.add_argument("--trials", type=int, default=128)
    p.add_argument("--seed", type=int, default=11)
    p.add_argument("--speed", type=float, default=1.5, help="SitTask.teacher_speed, m/s")
    p.add_argument("--min-distance", type=float,
                   help="SitTask.teacher_min_distance, m: the walk left where the teacher's part ends "
                        "(default: the task's)")
    p.add_argument("--seconds", type=float, default=6.0)
    p.add_argument("--json", action="store_true")
    a = p.parse_args(argv)
    r = teacher_walks(a.checkpoint, a.trials, a.seed, a.speed, a.seconds, a.min_distance)
    if a.json:
        print(json.dumps(r))
        return 0
    m = r["motion"]
    print(f"{r['trials']} trials at up to {r['teacher_speed_mps']} m/s to {r['teacher_min_distance_m']} m: "
          f"reached {r['reached']:.3f}, "
          f"falls {r['fall_rate']:.3f}; {m['contact_pairs']} contact pairs, skating {m['skating_ratio']}, "
          f"median slide {m['slide_median_mps']} m/s, walk speed {m['walk_speed_mps']} m/s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
