"""NavCon's task: follow a procedurally generated 2D root trajectory.

Goal: the next 10 root positions, 0.1 s apart, in the heading frame. Reward:
exp(-2 ||x_root - p_t||^2) on the floor plane. Terminates on a fall or when the root
strays beyond `fail_distance` from where it should be.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from simulation import humanoid as H
from simulation import observations as O
from simulation.observations import TRAJ_DT, future_points, trajectory_at
from simulation.humanoid import fallen_standing
from training.tasks.common import (CORNER_CONTACT, POSTURE_SCALE, REFERENCE_WALK_HEIGHT, SLIP_SCALE,
                                   foot_skate_term, foot_slip_term, place_states, pose_term)


@dataclass(frozen=True)
class TrajectoryStyle:
    max_speed: float = 1.5
    stop_prob: float = 0.15  # chance that a segment is a stop
    sharp_turn_prob: float = 0.1  # chance that a segment starts with a sharp turn
    max_turn_rate: float = 1.2  # rad/s of gentle curvature
    accel: float = 1.0  # m/s^2 speed change limit
    segment_s: tuple[float, float] = (1.0, 3.0)


def generate_trajectories(rng: np.random.Generator, start_xy: np.ndarray, start_heading: np.ndarray,
                          start_speed: np.ndarray, seconds: float,
                          style: TrajectoryStyle = TrajectoryStyle()) -> np.ndarray:
    """(n, K, 2) root positions at 0.1 s spacing: random segments of curvature and
    speed (including stops and sharp turns) with limited acceleration."""
    n = start_xy.shape[0]
    k_total = int(np.ceil(seconds / TRAJ_DT)) + 1
    pos = np.empty((n, k_total, 2))
    pos[:, 0] = start_xy
    heading = start_heading.astype(np.float64).copy()
    speed = np.clip(start_speed, 0.0, style.max_speed).astype(np.float64)
    target_speed = np.empty(n)
    turn_rate = np.empty(n)
    seg_left = np.zeros(n)
    for k in range(1, k_total):
        new = seg_left <= 0
        m = int(new.sum())
        if m:
            seg_left[new] = rng.uniform(*style.segment_s, m)
            stop = rng.random(m) < style.stop_prob
            target_speed[new] = np.where(stop, 0.0, rng.uniform(0.3, style.max_speed, m))
            turn_rate[new] = rng.uniform(-style.max_turn_rate, style.max_turn_rate, m) * (rng.random(m) < 0.7)
            sharp = (rng.random(m) < style.sharp_turn_prob) & (k > 1)
            heading[new] += np.where(sharp, rng.choice([-1, 1], m) * rng.uniform(np.pi / 4, 2 * np.pi / 3, m), 0.0)
        seg_left -= TRAJ_DT
        dv = np.clip(target_speed - speed, -style.accel * TRAJ_DT, style.accel * TRAJ_DT)
        speed += dv
        heading += turn_rate * TRAJ_DT * np.minimum(speed / 0.5, 1.0)
        pos[:, k, 0] = pos[:, k - 1, 0] + speed * TRAJ_DT * np.cos(heading)
        pos[:, k, 1] = pos[:, k - 1, 1] + speed * TRAJ_DT * np.sin(heading)
    return pos


def walk_away_paths(rng: np.random.Generator, start_xy: np.ndarray, heading: np.ndarray,
                    seconds: float) -> np.ndarray:
    """(n, K, 2) paths at 0.1 s spacing the way the service walks away from a seat
    after a get-up: stand still about as long as the scheduler's stand, then walk
    1.5-3.5 m at any bearing from rest to rest at the planner's speed and
    acceleration, with the scheduler's side step first when the bearing is more than
    TURN_START_DEG off the heading; then a procedural path from rest."""
    from planner.trajectory import timed_trajectory
    from worker.scheduler import TURN_START_DEG, TURN_STEP_DEG, TURN_STEP_M

    n = start_xy.shape[0]
    k_total = int(np.ceil(seconds / TRAJ_DT)) + 1
    stand_steps = np.round(rng.uniform(0.5, 1.5, n) / TRAJ_DT).astype(int)
    turn = rng.uniform(-np.pi, np.pi, n)
    bearing = heading + turn
    goal = start_xy + rng.uniform(1.5, 3.5, n)[:, None] * np.stack([np.cos(bearing), np.sin(bearing)], 1)
    tails = generate_trajectories(rng, goal, bearing, np.zeros(n), seconds)
    out = np.empty((n, k_total, 2))
    for i in range(n):
        way = [start_xy[i]]
        if abs(turn[i]) > np.radians(TURN_START_DEG):
            side = heading[i] + np.copysign(np.radians(TURN_STEP_DEG), turn[i])
            way.append(start_xy[i] + TURN_STEP_M * np.array([np.cos(side), np.sin(side)]))
        way.append(goal[i])
        walk = timed_trajectory(np.array(way), dt=TRAJ_DT).positions
        still = np.repeat(start_xy[i][None], stand_steps[i], axis=0)
        out[i] = np.concatenate([still, walk, tails[i, 1:]])[:k_total]
    return out


def _clip_paths(motion_lib, clip: np.ndarray, frames: np.ndarray, start_xy: np.ndarray,
                turn: np.ndarray, steps: int):
    """The reference clips' own futures from each start frame, placed like the start
    state: root paths at TRAJ_DT (n, K, 2) and joint angles per control step
    (n, steps + 1, 28), NaN after each clip ends; plus each path's last index."""
    n = len(clip)
    stride = int(round(TRAJ_DT / H.CONTROL_DT))
    k_max = steps // stride + 1
    paths = np.full((n, k_max, 2), np.nan)
    joints = np.full((n, steps + 1, H.NUM_DOF), np.nan)
    last = np.zeros(n, dtype=np.int64)
    c, s_ = np.cos(turn), np.sin(turn)
    for i, (ci, f) in enumerate(zip(clip, frames)):
        q = motion_lib.motions[ci].qpos[f:f + steps + 1]
        joints[i, :len(q)] = q[:, 7:]
        rel = q[::stride, :2] - q[0, :2]
        pts = np.stack([c[i] * rel[:, 0] - s_[i] * rel[:, 1], s_[i] * rel[:, 0] + c[i] * rel[:, 1]], 1)
        paths[i, :len(pts)] = pts + start_xy[i]
        last[i] = len(pts) - 1
    return paths, joints, last


@dataclass
class FollowTask:
    episode_s: float = 10.0
    # Generous: a policy that cannot walk yet must still learn to stand, not be cut off.
    fail_distance: float = 3.0
    style: TrajectoryStyle = TrajectoryStyle()
    goal_dim: int = O.FOLLOW_GOAL_DIM
    # Imitation curriculum: each episode first follows its start clip's own root path
    # while a DeepMimic-style pose term (weighted by `imitation_weight`, annealed to 0
    # by the trainer) rewards the clip's joint angles; a procedural path continues it.
    imitation_weight: float = 0.0
    # States where the get-up policy hands over (training/handover_states.py): a share
    # `handover_share` of the episodes start there, stand, and walk away as the
    # service plans it, since that walk is where the service's chains fall.
    handover_db: str | None = None
    handover_share: float = 0.0
    # Weight of a penalty on feet sliding on the floor (foot_slip_term); 0: the paper's reward.
    slip_penalty: float = 0.0
    slip_contact_m: float = CORNER_CONTACT  # corners this near the floor count as touching it
    slip_scale: float = SLIP_SCALE  # m/s where the penalty reaches 1 - 1/e
    # Weight of a penalty on each foot's lowest corner sliding while within 2 cm of
    # the floor (foot_skate_term: the skating figure itself); 0: no such term.
    skate_penalty: float = 0.0
    # Weight of a root-height term exp(-((h - posture_height) / POSTURE_SCALE)^2): the
    # shipped policy walks 2.7 cm lower than the walk clips (0.846 against 0.873 m,
    # clips' std 0.009), knees 12-18 degrees more bent, and its root height alone
    # tells it from the clips at AUC 0.82 (training.analysis.style_features); the
    # motion prior sees it and does not fix it. 0: no such term.
    posture_reward: float = 0.0
    posture_height: float = REFERENCE_WALK_HEIGHT

    @property
    def episode_steps(self) -> int:
        return int(round(self.episode_s / H.CONTROL_DT))

    def build_model(self):
        return H.build_model()

    def reset(self, rng, env_ids, motion_lib):
        qpos, qvel, task = self._clip_starts(rng, env_ids, motion_lib)
        if self.handover_share > 0.0 and self.handover_db:
            pick = np.flatnonzero(rng.random(len(qpos)) < self.handover_share)
            if len(pick):
                db_q, db_v = self._handover_states()
                f = rng.integers(len(db_q), size=len(pick))
                q, v = place_states(db_q[f], db_v[f], np.zeros((len(pick), 2)), rng.uniform(-np.pi, np.pi, len(pick)))
                qpos[pick], qvel[pick] = q, v
                heading = O.heading_yaw(O.body_states(q, v).rot[:, 0])
                task["traj"][pick] = walk_away_paths(rng, q[:, 0:2], heading, self.episode_s + 1.5)
                if "ref_joints" in task:
                    task["ref_joints"][pick] = np.nan  # no clip to imitate from here
        return qpos, qvel, task

    def _handover_states(self) -> tuple[np.ndarray, np.ndarray]:
        if getattr(self, "_handover_cache", None) is None:
            from training.state_db import load_handover_states

            self._handover_cache = load_handover_states(Path(self.handover_db))
        return self._handover_cache

    def _clip_starts(self, rng, env_ids, motion_lib):
        n = len(env_ids)
        clip, frames = motion_lib.sample_frames(rng, n)
        qpos, qvel = motion_lib.states(clip, frames)
        turn = rng.uniform(-np.pi, np.pi, n)
        qpos, qvel = place_states(qpos, qvel, np.zeros((n, 2)), turn)
        bs = O.body_states(qpos, qvel)
        heading = O.heading_yaw(bs.rot[:, 0])
        vel = qvel[:, 0:2]
        speed = np.linalg.norm(vel, axis=1)
        direction = np.where(speed > 0.2, np.arctan2(vel[:, 1], vel[:, 0]), heading)
        horizon = self.episode_s + 1.5
        if self.imitation_weight <= 0.0:
            traj = generate_trajectories(rng, qpos[:, 0:2], direction, speed, horizon, self.style)
            return qpos, qvel, {"traj": traj}
        paths, ref_joints, last = _clip_paths(motion_lib, clip, frames, qpos[:, 0:2], turn,
                                              self.episode_steps)
        # Continue each clip's path procedurally from where and how it ends.
        rows = np.arange(n)
        end = paths[rows, last]
        prev = paths[rows, np.maximum(last - 1, 0)]
        step = end - prev
        end_speed = np.where(last > 0, np.linalg.norm(step, axis=1) / TRAJ_DT, speed)
        end_dir = np.where(np.linalg.norm(step, axis=1) > 0.02, np.arctan2(step[:, 1], step[:, 0]), direction)
        tail = generate_trajectories(rng, end, end_dir, end_speed, horizon, self.style)
        k_total = tail.shape[1]
        traj = np.empty((n, k_total, 2))
        for i in range(n):
            head = paths[i, :last[i] + 1]
            traj[i] = np.concatenate([head, tail[i, 1:]])[:k_total]
        return qpos, qvel, {"traj": traj, "ref_joints": ref_joints}

    def goal(self, task, bs, steps):
        return O.follow_goal(bs, future_points(task["traj"], steps))

    def target_now(self, task, steps):
        return trajectory_at(task["traj"], (steps * H.CONTROL_DT)[:, None])[:, 0]

    def evaluate(self, task, bs, steps, qpos=None, sensordata=None):
        err = np.linalg.norm(bs.pos[:, 0, :2] - self.target_now(task, steps), axis=1)
        reward = np.exp(-2.0 * err ** 2)
        if self.imitation_weight > 0.0 and "ref_joints" in task and qpos is not None:
            ref = task["ref_joints"][np.arange(len(steps)), np.minimum(steps, task["ref_joints"].shape[1] - 1)]
            reward = reward + self.imitation_weight * pose_term(ref, qpos)
        if self.slip_penalty > 0.0:
            reward = reward - self.slip_penalty * foot_slip_term(bs, self.slip_contact_m, self.slip_scale)
        if self.skate_penalty > 0.0:
            reward = reward - self.skate_penalty * foot_skate_term(bs)
        if self.posture_reward > 0.0:
            reward = reward + self.posture_reward * np.exp(-((bs.pos[:, 0, 2] - self.posture_height) / POSTURE_SCALE) ** 2)
        fail = err > self.fail_distance
        return reward, err < 0.5, fail, np.zeros_like(fail)

    def fallen(self, bs):
        return fallen_standing(bs)

    def bc_motions(self, motion_lib):
        return motion_lib.motions

    def demo_goals(self, motion) -> np.ndarray:
        return demo_goals(motion)


def demo_goals(motion) -> np.ndarray:
    """Goal features a reference clip implies: its own root path over the next 0.9 s
    (extrapolated at the final velocity past the clip's end), for the BC warm start."""
    q = motion.qpos
    t_clip = np.arange(motion.num_frames) / motion.fps
    horizon = t_clip[-1] + 1.0
    t_traj = np.arange(0.0, horizon + TRAJ_DT, TRAJ_DT)
    vel_end = (q[-1, :2] - q[-2, :2]) * motion.fps
    xy = np.stack([np.interp(t_traj, t_clip, q[:, k]) for k in range(2)], axis=1)
    beyond = t_traj > t_clip[-1]
    xy[beyond] = q[-1, :2] + (t_traj[beyond] - t_clip[-1])[:, None] * vel_end
    steps = np.arange(motion.num_frames)
    bs = O.body_states(q, motion.qvel())
    traj = np.broadcast_to(xy, (motion.num_frames,) + xy.shape)
    # Trajectory starts at the clip's start, so "steps since start" is the frame index.
    return O.follow_goal(bs, future_points(traj, steps * (motion.fps * H.CONTROL_DT)))
