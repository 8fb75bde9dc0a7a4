"""Gait figures of a walking policy: does it step, shuffle or hop?

    python -m training.analysis.gait [--trials 64] [--seconds 10] [--model models/follow.onnx]

Runs the follow policy on the eval's held-out trajectories and measures, from the
feet's soles (ankle height less the 5 cm ankle-to-sole offset):

- cadence (touchdowns per second, both feet) and step length (distance between
  one foot's touchdown and the other's next, along the ground);
- swing clearance: the highest the sole gets in each swing phase (a shuffle stays
  within a couple of centimetres of the floor);
- flight share: frames with both feet off the ground (a walk has none; a hop or a
  run does);
- stance slide: the slide of each foot's lowest box corner over its contact pairs,
  as simulation.motion_quality defines it (planted feet do not slide; a foot rolling
  from heel to toe moves its ankle but not the corner it stands on).

Only frames while the root moves faster than 0.3 m/s count for cadence and steps.
"""
from __future__ import annotations

import argparse
import json

import numpy as np

from simulation import humanoid as H
from simulation import motion_quality as MQ
from simulation import observations as O

SOLE_OFFSET, CONTACT_HEIGHT, MOVING_SPEED = MQ.SOLE_OFFSET, MQ.SOLE_DOWN_M, MQ.MOVING_SPEED


def corner_slide(bs, dt: float) -> np.ndarray:
    """Slides of the feet's contact pairs (simulation.motion_quality's definition)."""
    return MQ.contact_slides(MQ.foot_corner_positions(bs), dt)


def gait_stats(qpos: np.ndarray, end: np.ndarray) -> dict:
    """Figures over trials; qpos (steps + 1, trials, nq) at the control rate, end the
    per-trial frame count before any reset."""
    dt = H.CONTROL_DT
    cadences, steps, clearances, flight, slide, speeds = [], [], [], [], [], []
    for i in range(qpos.shape[1]):
        q = qpos[: int(end[i]), i]
        if len(q) < 10:
            continue
        bs = O.body_states(q, np.zeros((len(q), H.QVEL_SIZE)))  # positions only
        feet = bs.pos[:, H.FOOT_BODY_IDS]  # (T, 2, 3)
        sole = feet[:, :, 2] - SOLE_OFFSET
        down = sole < CONTACT_HEIGHT
        root_speed = np.linalg.norm(np.gradient(q[:, :2], dt, axis=0), axis=1)
        moving = root_speed > MOVING_SPEED
        speeds.append(root_speed[moving])
        flight.append((~down[:, 0] & ~down[:, 1])[moving])
        slide.append(corner_slide(bs, dt))
        touch = []  # (frame, foot) of each touchdown while moving
        for f in range(2):
            on = np.flatnonzero(down[1:, f] & ~down[:-1, f]) + 1
            touch += [(k, f) for k in on if moving[k]]
            lift = np.flatnonzero(~down[1:, f] & down[:-1, f]) + 1
            for a in lift:  # the swing that starts here ends at the next touchdown
                nxt = on[on > a]
                if len(nxt) and moving[a]:
                    clearances.append(sole[a:nxt[0], f].max())
        if moving.sum() * dt > 1.0:
            cadences.append(len(touch) / (moving.sum() * dt))
        touch.sort()
        for (k0, f0), (k1, f1) in zip(touch, touch[1:]):
            if f0 != f1:
                steps.append(np.linalg.norm(feet[k1, f1, :2] - feet[k0, f0, :2]))

    def mean(x):
        x = np.concatenate([np.atleast_1d(np.asarray(a, float)) for a in x]) if len(x) else np.zeros(0)
        return round(float(x.mean()), 4) if x.size else None

    def median(x):
        x = np.concatenate(x) if len(x) else np.zeros(0)
        return round(float(np.median(x)), 4) if x.size else None

    return {"trials": int(qpos.shape[1]), "speed_mps": mean(speeds), "cadence_steps_per_s": mean(cadences),
            "step_length_m": mean(steps), "swing_clearance_m": mean(clearances),
            "flight_share": mean(flight), "stance_slide_mps": mean(slide),
            "stance_slide_median_mps": median(slide)}


def main(argv: list[str] | None = None) -> int:
    from worker.policy import open_policy
    from training.evaluate import _model_path
    from training.analysis.render_policy import rollout_qpos

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--trials", type=int, default=64)
    p.add_argument("--seconds", type=float, default=10.0)
    p.add_argument("--seed", type=int, default=11)
    p.add_argument("--model", default=None)
    a = p.parse_args(argv)
    policy = open_policy("follow", _model_path("follow", a.model), threads=2)
    _, qpos, end = rollout_qpos("follow", policy, a.trials, a.seed, a.seconds)
    print(json.dumps(gait_stats(qpos, end)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
