"""Behaviour-cloning warm start: teach the actor the reference motions before RL.

For every reference frame the input is the policy observation the frame implies
(character state + the task's goal derived from the clip itself) and the label is
the action whose PD target is the next frame's pose. Under physics this alone does
not walk, but it starts PPO from upright, reference-like postures instead of noise.
"""
from __future__ import annotations

import numpy as np
import torch

from simulation import humanoid as H
from simulation import observations as O


def bc_dataset(motions, demo_goals) -> tuple[np.ndarray, np.ndarray]:
    """`demo_goals(motion)` gives the task's goal features for every frame."""
    obs, act = [], []
    for m in motions:
        qv = m.qvel()
        bs = O.body_states(m.qpos, qv)
        o = np.concatenate([O.character_state(bs), demo_goals(m)], axis=1)[:-1]
        obs.append(o)
        act.append(next_pose_actions(m.qpos))
    return np.concatenate(obs), np.concatenate(act)


def next_pose_actions(qpos: np.ndarray) -> np.ndarray:
    """(frames - 1, 28) the action of each frame of a clip: the PD target a little
    past the next frame's joint angles along their velocity (the PD lags)."""
    target = qpos[1:, 7:] + 0.5 * (qpos[1:, 7:] - qpos[:-1, 7:])
    return np.clip(H.target_to_action(target), -1.0, 1.0)


def pretrain_actor(actor, obs: np.ndarray, actions: np.ndarray, steps: int = 3000,
                   lr: float = 1e-3, batch: int = 512, seed: int = 0) -> float:
    g = torch.Generator().manual_seed(seed)
    x = torch.as_tensor(obs, dtype=torch.float32)
    y = torch.as_tensor(actions, dtype=torch.float32)
    actor.norm.update(x)
    opt = torch.optim.Adam(actor.net.parameters(), lr=lr)
    loss = torch.zeros(())
    for _ in range(steps):
        idx = torch.randint(0, x.shape[0], (batch,), generator=g)
        loss = ((actor(x[idx]) - y[idx]) ** 2).mean()
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
    return float(loss.detach())
