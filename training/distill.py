"""Warm start of an interaction policy by distilling the trained follow policy.

A fresh sit actor first has to learn to walk to the seat, which PPO + AMP learns
slowly from a sparse approach reward. The follow policy already walks anywhere it is
told; here it is the teacher: steered along a path to a point in front of the seat
(around the object when the character starts behind it), it walks the sit task's
envs, and the sit actor is regressed onto its actions from the sit observations
(character state + object goal). The sit actor then starts PPO knowing how to reach
the seat, and RL has only the turning and sitting left to learn.

The teacher's path is only a device for making training data: the sit policy's
inputs stay the object goal of the issue (no path features).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from simulation import observations as O
from training.bc import pretrain_actor
from training.ppo_amp import load_actor

APPROACH_SPEED = 1.2  # m/s along the teacher's path
STOP_IN_FRONT = 0.45  # metres in front of the seat target where the path ends
CLEARANCE = 0.5  # metres beside the object's footprint when going around it


def approach_points(root_xy: np.ndarray, seat_xy: np.ndarray, facing_xy: np.ndarray,
                    half_width: np.ndarray) -> np.ndarray:
    """The next 10 path points (n, 10, 2) from the root to the stop point in front of
    the seat; from behind or beside the seat, first to a corner point out in front on
    the character's side, so the path does not cross the object."""
    side = np.stack([-facing_xy[:, 1], facing_xy[:, 0]], axis=1)
    rel = root_xy - seat_xy
    ahead = np.sum(rel * facing_xy, axis=1)
    lateral = np.sum(rel * side, axis=1)
    stop = seat_xy + STOP_IN_FRONT * facing_xy
    corner = seat_xy + 0.9 * facing_xy + np.sign(lateral + 1e-9)[:, None] * (half_width + CLEARANCE)[:, None] * side
    aim = np.where((ahead < 0.35)[:, None], corner, stop)
    delta = aim - root_xy
    dist = np.linalg.norm(delta, axis=1, keepdims=True)
    unit = delta / np.maximum(dist, 1e-6)
    reach = APPROACH_SPEED * O.TRAJ_DT * np.arange(1, O.FOLLOW_POINTS + 1)[None, :]
    return root_xy[:, None] + unit[:, None] * np.minimum(reach, dist)[..., None]


def teacher_dataset(env, teacher, rng: np.random.Generator, steps: int, noise: float = 0.03):
    """(sit observations, teacher actions) from `steps` control steps of every env,
    the teacher acting (with a little noise, so the data covers recoveries)."""
    task = env.task
    state = env.initial_state(rng)
    # Each env keeps its object across resets: its seat geometry is fixed.
    pos, yaw, corners, target = task.object_arrays(task.env_object)
    facing = np.stack([np.cos(yaw), np.sin(yaw)], axis=1)
    side = np.stack([-facing[:, 1], facing[:, 0]], axis=1)
    half_width = np.abs(np.einsum("nkj,nj->nk", corners[:, :, :2] - pos[:, None, :2], side)).max(axis=1)
    obs_list, act_list = [], []
    for _ in range(steps):
        bs = O.body_states(state.qpos, state.qvel)
        obs = env.observe(state, bs)
        pts = approach_points(bs.pos[:, 0, :2], target[:, :2], facing, half_width)
        teacher_obs = np.concatenate([O.character_state(bs), O.follow_goal(bs, pts)], axis=1)
        with torch.no_grad():
            action = teacher(torch.as_tensor(teacher_obs, dtype=torch.float32)).numpy()
        obs_list.append(obs.astype(np.float32))
        act_list.append(np.clip(action, -1.0, 1.0))
        state, _ = env.step(rng, state, action + noise * rng.standard_normal(action.shape))
    return np.concatenate(obs_list), np.concatenate(act_list)


def distill_warm_start(trainer, teacher_path: Path, steps: int = 240, fit_steps: int = 4000,
                       extra: tuple[np.ndarray, np.ndarray] | None = None, extra_share: float = 0.25) -> float:
    """Regress the trainer's actor onto the teacher walking the trainer's envs to
    their seats, and onto `extra` (observations, actions; e.g. the sit clips' frames,
    which show the turn and the lowering the teacher never does), repeated to make
    `extra_share` of the data; returns the final loss. The envs restart afterwards."""
    env = trainer.env
    task = env.task
    keep = task.clip_init_prob
    task.clip_init_prob = 0.0  # standing starts 1-5 m away: the approach is what is taught
    try:
        obs, actions = teacher_dataset(env, load_actor(teacher_path), np.random.default_rng(trainer.cfg.seed),
                                       steps)
    finally:
        task.clip_init_prob = keep
    if extra is not None and len(extra[0]):
        repeat = max(1, int(round(extra_share / (1 - extra_share) * len(obs) / len(extra[0]))))
        obs = np.concatenate([obs] + [extra[0].astype(np.float32)] * repeat)
        actions = np.concatenate([actions] + [extra[1].astype(np.float32)] * repeat)
    loss = pretrain_actor(trainer.actor, obs, actions, steps=fit_steps, seed=trainer.cfg.seed)
    trainer.state = env.initial_state(trainer.rng)
    trainer.obs = torch.as_tensor(env.observe(trainer.state), dtype=torch.float32)
    return loss
