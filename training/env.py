"""A batched MuJoCo environment of the character on CPU.

`reset(rng, state, mask) -> state` and `step(state, action) -> (state, StepOut)`, with
the task supplying the goal, reward and termination as small functions (see
training/tasks/). Physics runs at 120 Hz in `mujoco.rollout` across both cores; the
policy acts at 30 Hz with PD targets; observations come from simulation.observations,
the module the worker uses too.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np
from mujoco import rollout

from simulation import humanoid as H
from simulation import observations as O
from simulation.control import held_targets

_STATE_SPEC = mujoco.mjtState.mjSTATE_FULLPHYSICS
_QPOS = slice(1, 1 + H.QPOS_SIZE)
_QVEL = slice(1 + H.QPOS_SIZE, 1 + H.QPOS_SIZE + H.QVEL_SIZE)


@dataclass
class EnvState:
    physics: np.ndarray  # (N, nstate): MuJoCo full physics state per env
    steps: np.ndarray  # (N,) control steps since reset
    amp_prev: np.ndarray  # (N, 81) discriminator frame of the previous step
    task: dict = field(default_factory=dict)  # task arrays, (N, ...) each

    @property
    def qpos(self) -> np.ndarray:
        return self.physics[:, _QPOS]

    @property
    def qvel(self) -> np.ndarray:
        return self.physics[:, _QVEL]


@dataclass
class StepOut:
    obs: np.ndarray  # (N, 223 + goal) policy input after the step (after resets)
    task_reward: np.ndarray  # (N,)
    amp_obs: np.ndarray  # (N, 162): (previous frame, this frame) before any reset
    terminated: np.ndarray  # (N,) bool: fell or failed; no bootstrap
    truncated: np.ndarray  # (N,) bool: time limit or interaction early termination
    success: np.ndarray  # (N,) bool: task's success flag at this step
    final_obs: np.ndarray  # (N, obs) observation before reset, for bootstrapping truncation
    body_states: O.BodyStates  # what `obs` observes (after resets)


# Model sizes that do not size mjData (names and text live only in the model).
_NOT_DATA_LAYOUT = {"nnames", "nnames_map", "npaths", "nbuffer", "ntext", "ntextdata",
                    "ntuple", "ntupledata"}


def data_layout_key(model: mujoco.MjModel) -> tuple:
    """The model's sizes that shape its mjData: models with equal keys can share one
    `mujoco.rollout` call."""
    return tuple((name, getattr(model, name)) for name in sorted(dir(model))
                 if name.startswith("n") and name not in _NOT_DATA_LAYOUT
                 and isinstance(getattr(model, name), int))


def layout_groups(models: list) -> list[np.ndarray]:
    """Env indices grouped by their model's mjData layout, in order of first use."""
    groups: dict[tuple, list[int]] = {}
    for i, m in enumerate(models):
        groups.setdefault(data_layout_key(m), []).append(i)
    return [np.asarray(g) for g in groups.values()]


class BatchedEnv:
    def __init__(self, task, motion_lib, num_envs: int, nthread: int = 2):
        self.task = task
        self.motion_lib = motion_lib
        self.num_envs = num_envs
        # One model for all envs, or one per env (same size signature) where each env
        # holds its own object.
        self.models = task.build_models(num_envs) if hasattr(task, "build_models") else None
        self.model = self.models[0] if self.models else task.build_model()
        # mujoco.rollout steps a list of models only when they share one mjData layout;
        # since MuJoCo 4.2 the static BVH (sized by the furniture's geometry) is part
        # of it, so envs are stepped in groups of equal layout, one rollout each.
        self._groups = layout_groups(self.models) if self.models else [np.arange(num_envs)]
        self._group_models = [[self.models[i] for i in g] if self.models else self.model
                              for g in self._groups]
        self._group_datas = [[mujoco.MjData(self.models[g[0]] if self.models else self.model)
                              for _ in range(nthread)] for g in self._groups]
        self._rollout = rollout.Rollout(nthread=nthread)
        self._env_group = np.empty(num_envs, dtype=np.int64)
        for k, g in enumerate(self._groups):
            self._env_group[g] = k
        self.nstate = mujoco.mj_stateSize(self.model, _STATE_SPEC)
        self.obs_dim = O.CHARACTER_STATE_DIM + task.goal_dim
        # The discriminator sees two consecutive frames, plus the task's condition
        # (the object, for interaction tasks).
        self.amp_condition = getattr(task, "amp_condition", None)
        self.amp_dim = 2 * O.AMP_FRAME_DIM + (O.OBJECT_FEATURE_DIM if self.amp_condition else 0)
        self._control = np.zeros((num_envs, H.SUBSTEPS, self.model.nu))
        self._out = np.zeros((num_envs, H.SUBSTEPS, self.nstate))
        self._sensors = np.zeros((num_envs, H.SUBSTEPS, self.model.nsensordata))
        # Each layout group's rollout writes its own contiguous buffers (made once:
        # step() is the training loop's hot path), scattered back to the env rows.
        self._group_out = [np.zeros((len(g),) + self._out.shape[1:]) for g in self._groups]
        self._group_sensors = [np.zeros((len(g),) + self._sensors.shape[1:]) for g in self._groups]

    def scratch_data(self, env_index: int) -> mujoco.MjData:
        """An MjData laid out for env `env_index`'s model, for one-off computations."""
        return self._group_datas[self._env_group[env_index]][0]

    def close(self) -> None:
        self._rollout.close()

    # -- pure-ish functions of state ------------------------------------------------
    def initial_state(self, rng: np.random.Generator) -> EnvState:
        n = self.num_envs
        state = EnvState(np.zeros((n, self.nstate)), np.zeros(n, dtype=np.int64),
                         np.zeros((n, O.AMP_FRAME_DIM)), {})
        return self.reset(rng, state, np.ones(n, dtype=bool))

    def reset(self, rng: np.random.Generator, state: EnvState, mask: np.ndarray) -> EnvState:
        idx = np.flatnonzero(mask)
        if idx.size:
            self._reset_rows(rng, state, idx)
        return state

    def _reset_rows(self, rng: np.random.Generator, state: EnvState, idx: np.ndarray) -> O.BodyStates:
        """Restart rows `idx` of `state` in place; their new body states."""
        qpos, qvel, task_part = self.task.reset(rng, idx, self.motion_lib)
        state.physics[idx] = 0.0
        state.physics[idx, _QPOS] = qpos
        state.physics[idx, _QVEL] = qvel
        state.steps[idx] = 0
        bs = O.body_states(qpos, qvel)
        state.amp_prev[idx] = O.amp_frame(bs, qpos, qvel)
        for k, v in task_part.items():
            if k not in state.task:
                state.task[k] = np.zeros((self.num_envs,) + v.shape[1:], dtype=v.dtype)
            state.task[k][idx] = v
        return bs

    def observe(self, state: EnvState, bs: O.BodyStates | None = None) -> np.ndarray:
        if bs is None:
            bs = O.body_states(state.qpos, state.qvel)
        goal = self.task.goal(state.task, bs, state.steps)
        return np.concatenate([O.character_state(bs), goal], axis=1)

    def physics_step(self, physics: np.ndarray, action: np.ndarray) -> np.ndarray:
        """One control step of every env's physics (the service's control step,
        simulation.control, batched): the new (N, nstate) state; the substeps'
        sensor readings are left in `self._sensors`."""
        held_targets(action, out=self._control)
        if len(self._groups) == 1:
            self._rollout.rollout(self._group_models[0], self._group_datas[0], physics,
                                  self._control, state=self._out, sensordata=self._sensors)
        else:
            for g, models, datas, out, sensors in zip(self._groups, self._group_models, self._group_datas,
                                                      self._group_out, self._group_sensors):
                self._rollout.rollout(models, datas, physics[g], self._control[g],
                                      state=out, sensordata=sensors)
                self._out[g] = out
                self._sensors[g] = sensors
        return self._out[:, -1].copy()

    def step(self, rng: np.random.Generator, state: EnvState, action: np.ndarray
             ) -> tuple[EnvState, StepOut]:
        state.physics = self.physics_step(state.physics, action)
        state.steps += 1
        qpos, qvel = state.qpos, state.qvel
        bad = ~np.isfinite(state.physics).all(axis=1)
        if bad.any():  # a diverged env: treat as a fall and restart it
            state.physics[bad] = 0.0
            state.physics[bad, _QPOS] = H.standing_qpos()
        bs = O.body_states(qpos, qvel)
        amp_now = O.amp_frame(bs, qpos, qvel)
        amp_obs = np.concatenate([state.amp_prev, amp_now], axis=1)
        if self.amp_condition is not None:
            amp_obs = np.concatenate([amp_obs, self.amp_condition(state.task, bs)], axis=1)
        state.amp_prev = amp_now
        reward, success, task_fail, task_trunc = self.task.evaluate(state.task, bs, state.steps, qpos,
                                                                    sensordata=self._sensors)
        fell = self.task.fallen(bs) | bad
        terminated = fell | task_fail
        truncated = ~terminated & (task_trunc | (state.steps >= self.task.episode_steps))
        final_obs = self.observe(state, bs)
        done = terminated | truncated
        obs = final_obs
        if done.any():
            # bs becomes the state after the reset: the restarted rows' body states are
            # the reset's own, the other rows' are unchanged.
            idx = np.flatnonzero(done)
            rows = self._reset_rows(rng, state, idx)
            for mine, new in zip((bs.pos, bs.rot, bs.linvel, bs.angvel),
                                 (rows.pos, rows.rot, rows.linvel, rows.angvel)):
                mine[idx] = new
            obs = self.observe(state, bs)
        return state, StepOut(obs, reward, amp_obs, terminated, truncated, success, final_obs, bs)
