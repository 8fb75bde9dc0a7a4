"""The control step, the one place a policy action moves the character.

The policy acts every CONTROL_DT; its action in [-1, 1] becomes PD targets
(`humanoid.action_to_target`) for the position actuators, held for SUBSTEPS physics
steps of PHYSICS_DT. The worker steps one character with `control_step`; training
steps many at once with `mujoco.rollout` over `held_targets`: the same mj_step calls
on the same controls from the same state, warm start included (tests/test_parity.py
checks that the two agree to the bit).
"""
from __future__ import annotations

import mujoco
import numpy as np

from simulation import humanoid as H


def control_step(model, data, action: np.ndarray, ctrl: np.ndarray | None = None, before_physics=None) -> None:
    """One control step of one character, in place: PD targets into `data.ctrl`
    (or `ctrl`, a caller's live view of it), then SUBSTEPS physics steps.
    `before_physics(data)` runs in between (tests inject faults there)."""
    H.action_to_target(action, out=data.ctrl if ctrl is None else ctrl)
    if before_physics is not None:
        before_physics(data)
    # mujoco.rollout starts every control step's rollout without the constraint
    # solver's warm start; carrying it over instead changes the solution in the 13th
    # digit, and a fall against a chair diverges within 100 steps. Cleared here, the
    # worker's physics is the training physics to the bit.
    data.qacc_warmstart[:] = 0.0
    mujoco.mj_step(model, data, H.SUBSTEPS)


def held_targets(actions: np.ndarray, out: np.ndarray) -> np.ndarray:
    """(N, SUBSTEPS, NUM_DOF) controls for a batched rollout of one control step:
    each row's PD targets, held for every substep."""
    out[:] = H.action_to_target(actions)[:, None, :]
    return out
