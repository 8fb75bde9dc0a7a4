"""Pieces shared by the tasks: reference state init placement, pose terms, the foot-slip and skate
terms and the on-foot travel and tilt terms."""
from __future__ import annotations

import numpy as np

from simulation import humanoid as H
from simulation.motion import quat_mul

HEAD = H.BODY_NAMES.index("head")
PELVIS = 0


def place_states(qpos: np.ndarray, qvel: np.ndarray, xy: np.ndarray, yaw: np.ndarray
                 ) -> tuple[np.ndarray, np.ndarray]:
    """Move reference frames so the root stands at `xy` and their heading turns by `yaw`
    (about the root), keeping heights, joint angles and the motion itself."""
    qpos = qpos.copy()
    qvel = qvel.copy()
    c, s = np.cos(yaw), np.sin(yaw)
    q_yaw = np.stack([np.cos(yaw / 2), np.zeros_like(yaw), np.zeros_like(yaw), np.sin(yaw / 2)], 1)
    qpos[:, 0:2] = xy
    qpos[:, 3:7] = quat_mul(q_yaw, qpos[:, 3:7])
    vx, vy = qvel[:, 0].copy(), qvel[:, 1].copy()
    qvel[:, 0] = c * vx - s * vy
    qvel[:, 1] = s * vx + c * vy
    return qpos, qvel


def pose_term(ref_joints: np.ndarray, qpos: np.ndarray) -> np.ndarray:
    """DeepMimic-style pose reward exp(-2 sum (q_ref - q)^2) of the 28 joint angles;
    0 where there is no reference (a NaN row)."""
    valid = ~np.isnan(ref_joints[:, 0])
    err = np.sum((np.nan_to_num(ref_joints) - qpos[:, 7:]) ** 2, axis=1)
    return np.where(valid, np.exp(-2.0 * err), 0.0)


def root_term(ref_root: np.ndarray, qpos: np.ndarray) -> np.ndarray:
    """Root reward exp(-5 |p_ref - p|^2 - 2 dyaw^2) against reference root positions
    and headings (n, 4); 0 where there is no reference (a NaN row)."""
    from simulation.observations import heading_yaw, quat_to_mat

    valid = ~np.isnan(ref_root[:, 0])
    ref = np.nan_to_num(ref_root)
    pos_err = np.sum((ref[:, :3] - qpos[:, :3]) ** 2, axis=1)
    dyaw = np.angle(np.exp(1j * (ref[:, 3] - heading_yaw(quat_to_mat(qpos[:, 3:7])))))
    return np.where(valid, np.exp(-5.0 * pos_err - 2.0 * dyaw ** 2), 0.0)


# m/s. The 39.2M policy's per-step mean over its touching corners (landings and
# lift-offs included) is about 0.16 m/s: the term is 0.34 there, so it still has a
# slope (at 0.1 m/s the term was 0.92 on average in training: saturated).
SLIP_SCALE = 0.25
# m: the mean root height of the locomotion reference clips (tests/test_training.py
# checks it against them); POSTURE_SCALE the posture term's width.
REFERENCE_WALK_HEIGHT = 0.873
POSTURE_SCALE = 0.02
CORNER_CONTACT = 0.01  # a foot-box corner this close to the floor counts for the slip term


FEET_DOWN_M = 0.02  # a foot whose lowest corner is this close to the floor is down (motion_quality's contact)
FEET_UP_SCALE = 0.08  # m above that at which feet_up_term reaches 1


def feet_up_term(bs, down_m: float = FEET_DOWN_M, scale: float = FEET_UP_SCALE) -> np.ndarray:
    """(N,) in [0, 1]: how far the feet are off the floor, each foot's lowest
    foot-box corner above `down_m`, over `scale`, clipped to 1, averaged over both feet."""
    from simulation.motion_quality import foot_corner_positions

    lowest = foot_corner_positions(bs)[..., 2].min(axis=2)  # (N, 2)
    return np.clip((lowest - down_m) / scale, 0.0, 1.0).mean(axis=1)


def _foot_corners(bs) -> tuple[np.ndarray, np.ndarray]:
    """Both feet's box corners relative to each foot body in world axes (N, 2, 8, 3),
    and their heights above the floor (N, 2, 8)."""
    from simulation.motion_quality import foot_corner_arms

    arm = foot_corner_arms(bs)
    return arm, bs.pos[:, list(H.FOOT_BODY_IDS)][:, :, None, 2] + arm[..., 2]


def foot_slip_term(bs, contact_m: float = CORNER_CONTACT, scale: float = SLIP_SCALE) -> np.ndarray:
    """(N,) in [0, 1): 1 - exp(-(s / scale)^2), s the mean horizontal speed of the
    foot-box corners within `contact_m` of the floor (0 when none is): the stance
    slip simulation.motion_quality measures, from the bodies' velocities instead of
    frame steps. Its skating figure counts corners within 2 cm sliding faster than
    0.1 m/s, so `contact_m` 0.02 and `scale` 0.1 penalise exactly that (the defaults
    are the shipped policy's term)."""
    feet = list(H.FOOT_BODY_IDS)
    arm, height = _foot_corners(bs)
    vel = bs.linvel[:, feet][:, :, None, :] + np.cross(bs.angvel[:, feet][:, :, None, :], arm)
    on = height < contact_m
    speed = np.linalg.norm(vel[..., :2], axis=-1)
    s = (speed * on).sum(axis=(1, 2)) / np.maximum(on.sum(axis=(1, 2)), 1)
    return 1.0 - np.exp(-(s / scale) ** 2)


def foot_skate_term(bs) -> np.ndarray:
    """(N,) in [0, 1): the skating figure of simulation.motion_quality as a penalty.
    Per foot, its box's lowest corner; where that corner is within the figure's
    CONTACT_M of the floor, 1 - exp(-((v - SKATE_SPEED)+ / SKATE_SPEED)^2) with v the
    corner's horizontal speed (from the bodies' velocities); averaged over both feet.
    Slides under the figure's threshold cost nothing: the reference walks' stance
    creeps at 0.01-0.03 m/s (the mocap walks score 0.05-0.15 on this term, 0.08-0.21
    with no threshold, from their touch-downs). Unlike foot_slip_term it takes each
    foot's lowest corner, as the figure does, so a foot touching down or lifting off
    on one corner is not averaged away by the other foot's planted corners: that is
    where the shipped walk's skating is (98 % of it, training-log session 22)."""
    from simulation.motion_quality import CONTACT_M, SKATE_SPEED

    feet = list(H.FOOT_BODY_IDS)
    arm, height = _foot_corners(bs)
    lowest = np.argmin(height, axis=2)  # (N, 2)
    rows = np.arange(len(height))[:, None]
    foot = np.arange(2)[None, :]
    arm_low = arm[rows, foot, lowest]  # (N, 2, 3)
    vel = bs.linvel[:, feet] + np.cross(bs.angvel[:, feet], arm_low)
    speed = np.linalg.norm(vel[..., :2], axis=-1)
    on = height[rows, foot, lowest] < CONTACT_M
    excess = np.maximum(speed - SKATE_SPEED, 0.0) / SKATE_SPEED
    return (on * (1.0 - np.exp(-excess ** 2))).mean(axis=1)


# The sit reference clips on foot (training.analysis.style_features --phase on_foot,
# session 30): sideways root speed in the heading frame 0.10 / 0.24 / 0.42 m/s at
# the 50th / 90th / 99th percentile, backwards 0.26 / 0.48 at the 90th / 99th (the
# back and side steps to a seat); pelvis tilt 1 / 4 / 14 degrees with the root above
# ON_FOOT_ROOT_M. The 299M sit policy: sideways 0.66 / 1.82 / 2.34 m/s, tilt 18 / 32
# / 39 degrees. It strafes to the seat, leaning.
SIDEWAYS_FREE = 0.25  # m/s of sideways root speed that cost nothing
BACKWARDS_FREE = 0.3  # m/s backwards
TRAVEL_SCALE = 0.5  # m/s beyond those at which the term is 1 - 1/e
ON_FOOT_ROOT_M = 0.7  # a root above this is on its feet (standing ~0.87 m)
TILT_FREE = np.radians(8.0)
TILT_SCALE = np.radians(10.0)


def sideways_travel_term(bs) -> np.ndarray:
    """(N,) in [0, 1): 1 - exp(-(a^2 + b^2)), a the root's sideways speed in its
    heading frame beyond SIDEWAYS_FREE and b its backwards speed beyond
    BACKWARDS_FREE, each over TRAVEL_SCALE: people walk to a seat facing where they
    go and step back or aside only slowly."""
    from simulation.observations import heading_inverse

    v = np.einsum("nij,nj->ni", heading_inverse(bs), bs.linvel[:, PELVIS])
    sideways = np.maximum(np.abs(v[:, 1]) - SIDEWAYS_FREE, 0.0) / TRAVEL_SCALE
    backwards = np.maximum(-v[:, 0] - BACKWARDS_FREE, 0.0) / TRAVEL_SCALE
    return 1.0 - np.exp(-(sideways ** 2 + backwards ** 2))


def pelvis_tilt_term(bs) -> np.ndarray:
    """(N,) in [0, 1): 1 - exp(-((tilt - TILT_FREE)+ / TILT_SCALE)^2) with the root
    above ON_FOOT_ROOT_M, 0 below it (lowering onto a seat and seated, where the
    pelvis rolls back); tilt the angle between the pelvis's up axis and the world's."""
    tilt = np.arccos(np.clip(bs.rot[:, PELVIS, 2, 2], -1.0, 1.0))
    excess = np.maximum(tilt - TILT_FREE, 0.0) / TILT_SCALE
    return np.where(bs.pos[:, PELVIS, 2] > ON_FOOT_ROOT_M, 1.0 - np.exp(-excess ** 2), 0.0)
