"""Motion-quality figures of character motion, defined once.

The worker reports them per job (metrics.json), every `interscene eval` in its
`--json` line, and the same code runs over the reference clips, so each figure has
its floor beside it. Input: root-and-joint positions `qpos` (T, 35) sampled every
`dt` seconds; only positions are used, so a clip and a simulated rollout are
measured alike.

- Foot skating. Each foot is its collision box; at every frame take the box's
  lowest corner. A *contact pair* is two consecutive frames (t, t+1) at which that
  same corner is within `CONTACT_M` (2 cm) of the floor at both ends; its slide is
  the corner's horizontal speed from t to t+1. `skating_ratio` is the share of
  contact pairs (both feet, all frames, pooled) sliding faster than `SKATE_SPEED`
  (0.1 m/s); `slide_median_mps` is the median slide over the same pairs.
- Floor. The lowest foot point (over both feet's box corners) per frame:
  `penetration_max_m` / `penetration_mean_m` is how far it is below the floor
  (0 when above), `float_share` the share of frames with no foot point within
  `CONTACT_M` of the floor (a walk has almost none; a hop has some).
- Jerk. The third difference of every body's position over dt^3, its norm averaged
  over bodies and frames (m/s^3): jitter raises it.
- Walking (only frames where the root moves faster than `MOVING_SPEED`): speed,
  cadence (touchdowns of either foot per second) and step length (ground distance
  from one foot's touchdown to the other's next); a sole is down within 2.5 cm.
"""
from __future__ import annotations

from typing import Iterable

import numpy as np

from simulation import humanoid as H
from simulation import observations as O

CONTACT_M = 0.02  # a foot corner this close to the floor touches it
SKATE_SPEED = 0.1  # m/s: a contact pair sliding faster than this skates
SOLE_OFFSET = 0.05  # ankle (foot body origin) above the sole, standing flat
SOLE_DOWN_M = 0.025  # sole below this: the foot is down (touchdowns, for cadence)
MOVING_SPEED = 0.3  # m/s of the root: walking frames for the gait figures


def foot_box_corners() -> np.ndarray:
    """The 8 corners of the foot's collision box in the foot body frame (both feet
    have the same box)."""
    box = H.BODIES[H.BODY_NAMES.index("right_foot")].geoms[0]
    signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    return np.asarray(box.pos) + signs * np.asarray(box.size)


def _positions(qpos: np.ndarray) -> O.BodyStates:
    qpos = np.asarray(qpos, dtype=np.float64)
    return O.body_states(qpos, np.zeros((len(qpos), H.QVEL_SIZE)))


def foot_corner_arms(bs: O.BodyStates) -> np.ndarray:
    """Both feet's box corners relative to each foot body, in world axes, (T, 2, 8, 3)."""
    return np.matmul(foot_box_corners(), bs.rot[:, list(H.FOOT_BODY_IDS)].transpose(0, 1, 3, 2))


def foot_corner_positions(bs: O.BodyStates) -> np.ndarray:
    """World positions of both feet's box corners, (T, 2, 8, 3)."""
    return bs.pos[:, list(H.FOOT_BODY_IDS), None, :] + foot_corner_arms(bs)


def contact_pairs(corners: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The contact pairs of both feet: (frame t, foot, horizontal speed of the
    foot's lowest corner from t to t+1), each an array over the pairs."""
    if len(corners) < 2:
        return np.zeros(0, int), np.zeros(0, int), np.zeros(0)
    lowest = np.argmin(corners[..., 2], axis=2)  # (T, 2)
    t, f = np.meshgrid(np.arange(len(corners) - 1), np.arange(2), indexing="ij")
    c = lowest[:-1]
    now, nxt = corners[t, f, c], corners[t + 1, f, c]  # (T-1, 2, 3): the same corner
    pair = (now[..., 2] < CONTACT_M) & (nxt[..., 2] < CONTACT_M)
    speed = np.linalg.norm(nxt[..., :2] - now[..., :2], axis=-1) / dt
    return t[pair], f[pair], speed[pair]


def contact_slides(corners: np.ndarray, dt: float) -> np.ndarray:
    """Horizontal speeds of the lowest corner of each foot over its contact pairs."""
    return contact_pairs(corners, dt)[2]


def _walking(bs: O.BodyStates, qpos: np.ndarray, dt: float) -> dict:
    """Walking-frame speeds, cadence (or None) and step lengths of one sequence."""
    feet = bs.pos[:, H.FOOT_BODY_IDS]  # (T, 2, 3)
    down = feet[:, :, 2] - SOLE_OFFSET < SOLE_DOWN_M
    root_speed = np.linalg.norm(np.gradient(qpos[:, :2], dt, axis=0), axis=1)
    moving = root_speed > MOVING_SPEED
    touch = sorted((k, f) for f in range(2)
                   for k in np.flatnonzero(down[1:, f] & ~down[:-1, f]) + 1 if moving[k])
    cadence = len(touch) / (moving.sum() * dt) if moving.sum() * dt > 1.0 else None
    steps = [float(np.linalg.norm(feet[k1, f1, :2] - feet[k0, f0, :2]))
             for (k0, f0), (k1, f1) in zip(touch, touch[1:]) if f0 != f1]
    return {"speeds": root_speed[moving], "cadence": cadence, "steps": np.asarray(steps)}


def _round(x, digits: int = 4):
    return None if x is None else round(float(x), digits)


def motion_quality(sequences: Iterable[np.ndarray], dt: float, walking: bool = False) -> dict:
    """The figures over one or more qpos sequences (each (T, 35), frames `dt` apart),
    pooled: contact pairs, frames and steps of all sequences count alike."""
    slides, lowest, jerks, speeds, cadences, steps = [], [], [], [], [], []
    frames = 0
    for qpos in sequences:
        qpos = np.asarray(qpos, dtype=np.float64)
        if len(qpos) < 2:
            continue
        frames += len(qpos)
        bs = _positions(qpos)
        corners = foot_corner_positions(bs)
        slides.append(contact_slides(corners, dt))
        lowest.append(corners[..., 2].reshape(len(qpos), -1).min(axis=1))
        if len(qpos) >= 4:
            jerks.append(np.linalg.norm(np.diff(bs.pos, n=3, axis=0), axis=-1).ravel() / dt ** 3)
        if walking:
            w = _walking(bs, qpos, dt)
            speeds.append(w["speeds"])
            steps.append(w["steps"])
            if w["cadence"] is not None:
                cadences.append(w["cadence"])
    slide = np.concatenate(slides) if slides else np.zeros(0)
    low = np.concatenate(lowest) if lowest else np.zeros(0)
    jerk = np.concatenate(jerks) if jerks else np.zeros(0)
    out = {
        "frames": int(frames),
        "contact_pairs": int(slide.size),
        "skating_ratio": _round((slide > SKATE_SPEED).mean()) if slide.size else None,
        "slide_median_mps": _round(np.median(slide)) if slide.size else None,
        "penetration_max_m": _round(max(0.0, -low.min())) if low.size else None,
        "penetration_mean_m": _round(np.maximum(0.0, -low).mean(), 5) if low.size else None,
        "float_share": _round((low > CONTACT_M).mean()) if low.size else None,
        "jerk_mean_mps3": _round(jerk.mean(), 1) if jerk.size else None,
    }
    if walking:
        speed = np.concatenate(speeds) if speeds else np.zeros(0)
        step = np.concatenate(steps) if steps else np.zeros(0)
        out.update({
            "walk_speed_mps": _round(speed.mean()) if speed.size else None,
            "cadence_steps_per_s": _round(np.mean(cadences)) if cadences else None,
            "step_length_m": _round(step.mean()) if step.size else None,
        })
    return out
