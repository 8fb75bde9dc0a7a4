"""Goal-conditioned PPO with an adversarial motion prior, on CPU, in one file.

r = w_task * r_task + w_style * r_style, where r_style = max(0, 1 - 0.25 (D - 1)^2)
comes from a least-squares discriminator over consecutive reduced character states
(reference transitions -> +1, policy transitions -> -1) with a gradient penalty on
the reference samples and a replay buffer of past policy transitions.

Every hyperparameter lives in `AmpPpoConfig`. The environment is training/env.py;
the task is any object from training/tasks/.
"""
from __future__ import annotations

import contextlib
import copy
import functools
import json
import math
import threading
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import torch
from torch import nn

from simulation import observations as O


@functools.cache
def cpu_has_bf16() -> bool:
    """Whether this CPU multiplies bf16 in hardware (Linux: the amx_bf16 or avx512_bf16
    flag; the AMD EPYC of sessions 18-26 has the second: the discriminator step runs
    2.7-3.2x faster in bf16 than in float32 there)."""
    try:
        flags = Path("/proc/cpuinfo").read_text()
    except OSError:
        return False
    return "amx_bf16" in flags or "avx512_bf16" in flags


@dataclass
class AmpPpoConfig:
    num_envs: int = 512
    horizon: int = 32  # control steps per env per iteration
    gamma: float = 0.99
    gae_lambda: float = 0.95
    # One pass over each batch: on 6.5M env-steps of the shipped sit's recipe it sat
    # as precisely as two (27.8-35.9 against 32.7-39.8 mm over two seeds each) and
    # 1.3x sooner in wall time (docs/training-log.md, "Session 26").
    epochs: int = 1
    minibatches: int = 4
    clip: float = 0.2
    value_clip: float = 0.2
    lr: float = 1e-4  # initial; adapted to keep the policy's KL step near desired_kl
    desired_kl: float = 0.02
    lr_bounds: tuple[float, float] = (1e-6, 1e-3)
    disc_lr: float = 1e-4
    max_grad_norm: float = 1.0
    # Initial exploration noise in action units (about 8 deg on a hip), learned per
    # action dimension within std_bounds. Fixed noise alone topples a standing pose
    # within ~1 s here (0.055: 35 steps; 0.02: 82 steps), so PPO may lower it where
    # balance needs it.
    action_std: float = 0.05
    std_bounds: tuple[float, float] = (0.005, 0.2)
    actor_hidden: tuple[int, ...] = (512, 256)
    critic_hidden: tuple[int, ...] = (512, 256)
    disc_hidden: tuple[int, ...] = (512, 256)
    task_reward_weight: float = 0.5
    style_reward_weight: float = 0.5
    disc_grad_penalty: float = 5.0
    disc_logit_reg: float = 0.01
    disc_weight_decay: float = 1e-4
    disc_replay_size: int = 200_000
    # Imitation curriculum (tasks with an `imitation_weight`): a pose-tracking term of
    # the start clip, from this weight down to 0 over this many env-steps.
    imitation_weight: float = 1.0
    imitation_anneal_steps: int = 40_000_000
    # Behaviour-cloning term on the task's reference (observation, action) pairs
    # (tasks with `bc_pairs`, e.g. sit: the turn, the lowering and the seated frames
    # aligned to every training object), added to the actor loss with this weight
    # in every minibatch; 0 turns it off. It keeps the policy's knees and hips at
    # the clips' while PPO explores: RL alone settled on stiff legs on the seat.
    bc_weight: float = 0.0
    # The walk teacher: the actor's mean is also regressed, in every minibatch, onto
    # the actions of the follow actor in `teacher_checkpoint` on the samples where the
    # task's `teacher_goal` says it applies (sit: on foot, far from the seat), labelled
    # on the states the actor itself visits (DAgger, Ross et al. 2011). The follow
    # policy walks on 0.04 skating, the sit policy's own walk on 0.4-0.5. 0: off.
    teacher_weight: float = 0.0
    teacher_checkpoint: str = ""
    obs_clip: float = 5.0
    # Autocast the discriminator to bf16 where the CPU multiplies it in hardware
    # (elsewhere bf16 is emulated: on an older AMD EPYC the update took 37 s instead of
    # 8). Never the actor: bf16's 8-bit mantissa turns the PPO ratio of a 28-D Gaussian
    # with std 0.055 into noise.
    disc_bf16: bool = True
    # Samples per minibatch for the discriminator step (as many policy as reference
    # transitions) and for the behaviour-cloning term; 0: the PPO minibatch. Three sit
    # runs with 1,024 ended at 37-46 mm seated error after 6.5M env-steps where the
    # full minibatch ended at 32-33 mm (docs/training-log.md, "Session 25"); repeats
    # with another seed later spread such runs over 28-40 mm ("Session 26"), so that
    # was within noise. The penalty subset and bf16 below make the whole-minibatch
    # step cheap anyway (185 -> 40 ms a 4,096 minibatch on one core).
    disc_minibatch: int = 0
    bc_minibatch: int = 0
    # The gradient penalty on this many of a step's reference samples (0: all of
    # them), forwarded apart from the rest so that the double backward runs over the
    # subset only: it is a mean over samples, so the subset estimates it unbiased,
    # while the least-squares loss keeps the whole minibatch. 1,024 of 4,096 halves
    # the step (194 -> 104 ms on one core).
    disc_gp_samples: int = 1024
    # Instance noise: Gaussian noise, in units of each feature's reference std, added
    # to both the reference and the policy transitions of every discriminator step
    # (not to the style reward's inputs). The follow reference set is 2,290
    # transitions; a (512, 256) discriminator scores held-out ones 0.24 below those it
    # trained on (training.analysis.disc_holdout), and the training one ended at
    # +-0.95, where the reward is ~0.09 and flat. Noise keeps the two sets
    # overlapping, so the score stays graded (docs/training-log.md, "Session 29").
    # 0: none.
    disc_input_noise: float = 0.0
    # Collect the next batch while the learner updates on the last one (a second
    # thread: MuJoCo's rollout and torch release the GIL; keep torch_threads at 1).
    # Each batch is then acted by the policy from one update earlier; the update clips
    # its step against the policy it starts from and weights each sample by that
    # policy's probability over the acting one's (decoupled PPO, Hilton et al. 2021),
    # which in sequential mode is 1.
    overlap_collection: bool = True
    is_weight_max: float = 2.0  # cap on that weight
    seed: int = 0
    torch_threads: int = 1  # the learner on one core: robust when the other core is busy
    checkpoint_minutes: float = 10.0


class RunningNorm(nn.Module):
    """Running mean/std of inputs (Welford over batches), used as a fixed layer."""

    def __init__(self, dim: int, clip: float = 5.0):
        super().__init__()
        self.register_buffer("mean", torch.zeros(dim, dtype=torch.float64))
        self.register_buffer("var", torch.ones(dim, dtype=torch.float64))
        self.register_buffer("count", torch.tensor(1e-4, dtype=torch.float64))
        self.clip = clip

    @torch.no_grad()
    def update(self, x: torch.Tensor) -> None:
        x = x.reshape(-1, x.shape[-1]).double()
        b_mean, b_var, b_n = x.mean(0), x.var(0, unbiased=False), x.shape[0]
        delta = b_mean - self.mean
        tot = self.count + b_n
        self.mean += delta * b_n / tot
        self.var = (self.var * self.count + b_var * b_n + delta ** 2 * self.count * b_n / tot) / tot
        self.count = tot

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        # A floor on the scale: inputs nearly constant in early data (standing still)
        # must not become hair-triggers once the policy moves.
        std = torch.clamp(torch.sqrt(self.var.float()), min=0.02)
        return torch.clamp((x - self.mean.float()) / std, -self.clip, self.clip)


def mlp(inp: int, hidden: tuple[int, ...], out: int) -> nn.Sequential:
    layers: list[nn.Module] = []
    last = inp
    for h in hidden:
        layers += [nn.Linear(last, h), nn.SiLU()]
        last = h
    layers.append(nn.Linear(last, out))
    return nn.Sequential(*layers)


class Actor(nn.Module):
    """Deterministic mean of a Gaussian policy with normalisation built in (ONNX export
    takes raw observations)."""

    def __init__(self, obs_dim: int, act_dim: int, hidden, clip: float, init_std: float = 0.05):
        super().__init__()
        self.norm = RunningNorm(obs_dim, clip)
        self.net = mlp(obs_dim, hidden, act_dim)
        self.log_std = nn.Parameter(torch.full((act_dim,), float(np.log(init_std))))
        with torch.no_grad():
            self.net[-1].weight.mul_(0.01)
            self.net[-1].bias.zero_()

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.net(self.norm(obs))


def load_actor(path: Path) -> Actor:
    """The actor of a training checkpoint (normalisation included), in eval mode."""
    ckpt = torch.load(path, weights_only=False)
    state = ckpt["actor"]
    obs_dim, act_dim = state["net.0.weight"].shape[1], state["log_std"].shape[0]
    actor = Actor(obs_dim, act_dim, tuple(ckpt["config"]["actor_hidden"]), ckpt["config"]["obs_clip"])
    actor.load_state_dict(state)
    return actor.eval()


class Critic(nn.Module):
    def __init__(self, obs_dim: int, hidden, clip: float):
        super().__init__()
        self.norm = RunningNorm(obs_dim, clip)
        self.net = mlp(obs_dim, hidden, 1)
        # Value targets are normalised by their running scale.
        self.register_buffer("ret_mean", torch.zeros(()))
        self.register_buffer("ret_std", torch.ones(()))

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.net(self.norm(obs)).squeeze(-1)


class Discriminator(nn.Module):
    def __init__(self, amp_dim: int, hidden, demo_mean: np.ndarray, demo_std: np.ndarray):
        super().__init__()
        self.register_buffer("mean", torch.as_tensor(demo_mean, dtype=torch.float32))
        self.register_buffer("std", torch.as_tensor(np.maximum(demo_std, 1e-2), dtype=torch.float32))
        self.trunk = mlp(amp_dim, hidden[:-1], hidden[-1])
        self.act = nn.SiLU()
        self.head = nn.Linear(hidden[-1], 1)

    def forward(self, amp_obs: torch.Tensor) -> torch.Tensor:
        x = torch.clamp((amp_obs - self.mean) / self.std, -10.0, 10.0)
        return self.head(self.act(self.trunk(x))).squeeze(-1)

    @torch.no_grad()
    def style_reward(self, amp_obs: torch.Tensor) -> torch.Tensor:
        d = self.forward(amp_obs)
        return torch.clamp(1.0 - 0.25 * (d - 1.0) ** 2, min=0.0)

    def with_instance_noise(self, amp_obs: torch.Tensor, noise: float, generator=None) -> torch.Tensor:
        """`amp_obs` plus Gaussian noise of `noise` reference stds per feature (0: as is)."""
        if noise <= 0.0:
            return amp_obs
        return amp_obs + noise * self.std * torch.randn(amp_obs.shape, generator=generator)


def discriminator_loss(disc: Discriminator, demo: torch.Tensor, policy: torch.Tensor, cfg: AmpPpoConfig,
                       forward_context=contextlib.nullcontext):
    """The discriminator's loss on a minibatch: least squares to +1 (reference) and
    -1 (policy), the gradient penalty on the first `cfg.disc_gp_samples` reference
    samples (0: all; forwarded apart so the double backward runs over them only),
    and the logit and weight decay terms. `forward_context` wraps the forward passes
    (the learner's bf16 autocast). Returns (loss, D(reference), D(policy), penalty)."""
    m = demo.shape[0]
    gp_n = min(m, cfg.disc_gp_samples or m)
    demo_gp = demo[:gp_n].clone().requires_grad_(True)
    with forward_context():
        d_demo_gp = disc(demo_gp).float()
        d_demo = torch.cat([d_demo_gp, disc(demo[gp_n:]).float()]) if gp_n < m else d_demo_gp
        d_pol = disc(policy).float()
    loss_demo = ((d_demo - 1.0) ** 2).mean()
    loss_pol = ((d_pol + 1.0) ** 2).mean()
    grad = torch.autograd.grad(d_demo_gp.sum(), demo_gp, create_graph=True)[0]
    gp = grad.pow(2).sum(-1).mean()
    loss = 0.5 * (loss_demo + loss_pol) + cfg.disc_grad_penalty * gp \
        + cfg.disc_logit_reg * disc.head.weight.pow(2).sum() \
        + cfg.disc_weight_decay * sum(p.pow(2).sum() for p in disc.trunk.parameters())
    return loss, d_demo, d_pol, gp


@dataclass
class Rollout:
    """Storage for one iteration of experience, (horizon, num_envs, ...), with the
    acting policy's log-probabilities and the observation the batch ended on (to
    bootstrap from)."""

    obs: torch.Tensor
    actions: torch.Tensor
    logp: torch.Tensor  # log-probability of each action under the acting policy
    rewards: torch.Tensor  # task reward; the update adds the style reward
    dones: torch.Tensor  # episode ended after this step (for GAE)
    terminal_values: torch.Tensor  # bootstrap value added on truncation
    amp_obs: torch.Tensor
    last_obs: torch.Tensor  # (num_envs, obs_dim)
    teacher_actions: torch.Tensor  # the walk teacher's action for each observation
    teacher_mask: torch.Tensor  # 1 where the teacher applies

    @staticmethod
    def allocate(horizon, n, obs_dim, act_dim, amp_dim) -> "Rollout":
        z = lambda *s: torch.zeros(*s)
        return Rollout(z(horizon, n, obs_dim), z(horizon, n, act_dim), z(horizon, n),
                       z(horizon, n), z(horizon, n), z(horizon, n), z(horizon, n, amp_dim),
                       z(n, obs_dim), z(horizon, n, act_dim), z(horizon, n))


def compute_gae(r: Rollout, rewards: torch.Tensor, values: torch.Tensor, last_value: torch.Tensor,
                gamma: float, lam: float) -> tuple[torch.Tensor, torch.Tensor]:
    """Advantages and returns of `r` with `rewards` and the critic's `values`, both
    (horizon, num_envs)."""
    horizon = rewards.shape[0]
    adv = torch.zeros_like(rewards)
    next_adv = torch.zeros_like(last_value)
    next_value = last_value
    for t in reversed(range(horizon)):
        not_done = 1.0 - r.dones[t]
        # Truncated steps bootstrap from the value of their final observation.
        reward = rewards[t] + gamma * r.terminal_values[t]
        delta = reward + gamma * next_value * not_done - values[t]
        next_adv = delta + gamma * lam * not_done * next_adv
        adv[t] = next_adv
        next_value = values[t]
    return adv, adv + values


class AmpPpo:
    def __init__(self, cfg: AmpPpoConfig, env, demo_amp: np.ndarray, run_dir: Path):
        self.cfg = cfg
        self.env = env
        self.run_dir = Path(run_dir)
        # Stored with every checkpoint as it stands (the trainer's caller sets it:
        # the run's resolved recipe, training/recipes).
        self.checkpoint_extra: dict = {}
        self.run_dir.mkdir(parents=True, exist_ok=True)
        torch.manual_seed(cfg.seed)
        torch.set_num_threads(cfg.torch_threads)
        self.rng = np.random.default_rng(cfg.seed)
        obs_dim, act_dim, amp_dim = env.obs_dim, 28, env.amp_dim
        self.actor = Actor(obs_dim, act_dim, cfg.actor_hidden, cfg.obs_clip, cfg.action_std)
        self.critic = Critic(obs_dim, cfg.critic_hidden, cfg.obs_clip)
        self.disc = Discriminator(amp_dim, cfg.disc_hidden, demo_amp.mean(0), demo_amp.std(0))
        self.demo = torch.as_tensor(demo_amp, dtype=torch.float32)
        self.lr = cfg.lr
        self.opt = torch.optim.Adam(list(self.actor.parameters()) + list(self.critic.parameters()), lr=cfg.lr)
        self.disc_opt = torch.optim.Adam(self.disc.parameters(), lr=cfg.disc_lr)
        self.replay = torch.zeros(cfg.disc_replay_size, amp_dim)
        self.replay_fill = 0
        self.replay_next = 0
        # Two buffers: with overlap_collection one fills while the learner reads the other.
        self.buffers = [Rollout.allocate(cfg.horizon, cfg.num_envs, obs_dim, act_dim, amp_dim)
                        for _ in range(2 if cfg.overlap_collection else 1)]
        # The acting noise has its own generator: the learner's shuffles use torch's
        # global one, possibly at the same time in the other thread.
        self.action_rng = torch.Generator().manual_seed(cfg.seed)
        self._pending: Rollout | None = None  # collected, not yet learned (overlap_collection)
        self.bc_obs = self.bc_actions = None
        if cfg.bc_weight > 0.0:
            if not hasattr(env.task, "bc_pairs"):
                raise ValueError(f"bc_weight > 0 needs a task with bc_pairs; {type(env.task).__name__} has none")
            bc_obs, bc_actions = env.task.bc_pairs()
            self.bc_obs = torch.as_tensor(bc_obs, dtype=torch.float32)
            self.bc_actions = torch.as_tensor(bc_actions, dtype=torch.float32)
        self.teacher = None
        if cfg.teacher_weight > 0.0:
            if not hasattr(env.task, "teacher_goal"):
                raise ValueError(f"teacher_weight > 0 needs a task with teacher_goal; "
                                 f"{type(env.task).__name__} has none")
            if not cfg.teacher_checkpoint or not Path(cfg.teacher_checkpoint).exists():
                raise ValueError(f"teacher_weight > 0 needs teacher_checkpoint: no file {cfg.teacher_checkpoint!r}")
            self.teacher = load_actor(Path(cfg.teacher_checkpoint))
        self.iteration = 0
        self.env_steps = 0
        self.train_seconds = 0.0
        self.state = env.initial_state(self.rng)
        self.obs = torch.as_tensor(env.observe(self.state), dtype=torch.float32)
        self.actor.norm.update(self.obs)
        self.critic.norm.update(self.obs)
        self.ep_return = np.zeros(cfg.num_envs)
        self.ep_len = np.zeros(cfg.num_envs)
        self.finished_returns: list[float] = []
        self.finished_lens: list[float] = []

    # -- acting -----------------------------------------------------------------------
    def _std(self, actor: Actor | None = None) -> torch.Tensor:
        lo, hi = self.cfg.std_bounds
        log_std = (actor or self.actor).log_std
        return torch.exp(torch.clamp(log_std, float(np.log(lo)), float(np.log(hi))))

    def imitation_weight(self) -> float:
        cfg = self.cfg
        return max(0.0, cfg.imitation_weight * (1.0 - self.env_steps / cfg.imitation_anneal_steps))

    @torch.no_grad()
    def collect(self, s: Rollout, actor: Actor, critic: Critic) -> dict:
        """One batch of experience into `s`, acted by `actor` (bootstrapped by `critic`
        on truncation): the learner's own networks, or copies of them while it learns."""
        cfg = self.cfg
        if hasattr(self.env.task, "imitation_weight"):
            self.env.task.imitation_weight = self.imitation_weight()
        std = self._std(actor)
        task_r, success = [], []
        # the body states self.obs observes (then each step's own), for the walk teacher
        bs = O.body_states(self.state.qpos, self.state.qvel) if self.teacher is not None else None
        for t in range(cfg.horizon):
            mean = actor(self.obs)
            action = mean + std * torch.randn(mean.shape, generator=self.action_rng)
            if self.teacher is not None:
                self._label_teacher(s, t, bs)
            s.obs[t] = self.obs
            s.actions[t] = action
            s.logp[t] = torch.distributions.Normal(mean, std).log_prob(action).sum(-1)
            self.state, out = self.env.step(self.rng, self.state, action.numpy().astype(np.float64))
            bs = out.body_states
            s.amp_obs[t] = torch.as_tensor(out.amp_obs, dtype=torch.float32)
            s.rewards[t] = torch.as_tensor(out.task_reward, dtype=torch.float32)
            done = out.terminated | out.truncated
            s.dones[t] = torch.as_tensor(done, dtype=torch.float32)
            tv = torch.zeros(cfg.num_envs)
            if out.truncated.any():
                idx = np.flatnonzero(out.truncated)
                tv[idx] = self._value(torch.as_tensor(out.final_obs[idx], dtype=torch.float32), critic)
            s.terminal_values[t] = tv
            self.obs = torch.as_tensor(out.obs, dtype=torch.float32)
            task_r.append(out.task_reward.mean())
            success.append(out.success.mean())
            self.ep_len += 1
            self.ep_return += out.task_reward
            for i in np.flatnonzero(done):
                self.finished_returns.append(self.ep_return[i])
                self.finished_lens.append(self.ep_len[i])
                self.ep_return[i] = 0.0
                self.ep_len[i] = 0
        s.last_obs.copy_(self.obs)
        self.env_steps += cfg.horizon * cfg.num_envs
        return {"task_reward": float(np.mean(task_r)), "success": float(np.mean(success))}

    def _label_teacher(self, s: Rollout, t: int, bs: O.BodyStates) -> None:
        """The walk teacher's action on the state `self.obs` observes (body states `bs`),
        and its mask."""
        goal, applies = self.env.task.teacher_goal(self.state.task, bs)
        teacher_obs = torch.cat([self.obs[:, :O.CHARACTER_STATE_DIM], torch.as_tensor(goal, dtype=torch.float32)], 1)
        s.teacher_actions[t] = self.teacher(teacher_obs).clamp(-1.0, 1.0)
        s.teacher_mask[t] = torch.as_tensor(applies, dtype=torch.float32)

    def _value(self, obs: torch.Tensor, critic: Critic | None = None) -> torch.Tensor:
        critic = critic or self.critic
        return critic(obs) * critic.ret_std + critic.ret_mean

    # -- learning ---------------------------------------------------------------------
    def _autocast(self):
        return torch.autocast("cpu", dtype=torch.bfloat16, enabled=self.cfg.disc_bf16 and cpu_has_bf16())

    def update(self, s: Rollout) -> dict:
        """Learn from the batch `s`: its style reward from the discriminator as it
        stands, then PPO epochs with a discriminator step per minibatch."""
        cfg = self.cfg
        n = cfg.horizon * cfg.num_envs
        flat = lambda x: x.reshape(n, *x.shape[2:])
        obs, actions, acting_logp, amp_policy = flat(s.obs), flat(s.actions), flat(s.logp), flat(s.amp_obs)
        teacher_actions, teacher_mask = flat(s.teacher_actions), flat(s.teacher_mask)
        with torch.no_grad():
            style = self.disc.style_reward(amp_policy).reshape(s.rewards.shape)
            rewards = cfg.task_reward_weight * s.rewards + cfg.style_reward_weight * style
            # The policy and critic the update starts from (in sequential mode, the ones
            # that acted): the proximal point of each step and the values for GAE.
            start_means = self.actor(obs)
            start_std = self._std().detach()
            start_logp = torch.distributions.Normal(start_means, start_std).log_prob(actions).sum(-1)
            values = self._value(obs).reshape(s.rewards.shape)
            last_value = self._value(s.last_obs)
        adv, returns = compute_gae(s, rewards, values, last_value, cfg.gamma, cfg.gae_lambda)
        with torch.no_grad():
            self.critic.ret_mean.copy_(0.9 * self.critic.ret_mean + 0.1 * returns.mean())
            self.critic.ret_std.copy_(0.9 * self.critic.ret_std + 0.1 * returns.std().clamp(min=1e-2))
        is_weight = torch.exp(start_logp - acting_logp).clamp(max=cfg.is_weight_max)
        old_values, adv, returns = flat(values), flat(adv), flat(returns)
        adv = (adv - adv.mean()) / (adv.std() + 1e-8)
        v_scale, v_shift = self.critic.ret_std, self.critic.ret_mean
        old_values_n = (old_values - v_shift) / v_scale
        returns_n = (returns - v_shift) / v_scale
        mb = n // cfg.minibatches
        disc_mb = min(mb, cfg.disc_minibatch or mb)
        bc_mb = cfg.bc_minibatch or mb
        log = {"policy_loss": 0.0, "value_loss": 0.0, "disc_loss": 0.0, "disc_demo": 0.0,
               "disc_policy": 0.0, "grad_penalty": 0.0, "clip_frac": 0.0, "kl": 0.0, "bc_loss": 0.0,
               **({"teacher_loss": 0.0} if self.teacher is not None else {})}
        count = 0
        for _ in range(cfg.epochs):
            perm = torch.randperm(n)
            for k in range(cfg.minibatches):
                idx = perm[k * mb:(k + 1) * mb]
                mean = self.actor(obs[idx])
                std = self._std()
                with torch.no_grad():
                    # KL(start || new) of diagonal Gaussians; adapt the step to it.
                    kl = (torch.log(std / start_std) + (start_std ** 2 + (start_means[idx] - mean) ** 2)
                          / (2 * std ** 2) - 0.5).sum(-1).mean()
                    lo, hi = cfg.lr_bounds
                    if kl > 2.0 * cfg.desired_kl:
                        self.lr = max(lo, self.lr / 1.5)
                    elif kl < 0.5 * cfg.desired_kl:
                        self.lr = min(hi, self.lr * 1.5)
                    for group in self.opt.param_groups:
                        group["lr"] = self.lr
                log["kl"] += float(kl)
                logp = torch.distributions.Normal(mean, std).log_prob(actions[idx]).sum(-1)
                ratio = torch.exp(logp - start_logp[idx])
                a = adv[idx]
                pl = -(is_weight[idx] * torch.min(ratio * a, torch.clamp(ratio, 1 - cfg.clip, 1 + cfg.clip) * a)).mean()
                v = self.critic(obs[idx])
                v_clipped = old_values_n[idx] + torch.clamp(v - old_values_n[idx], -cfg.value_clip, cfg.value_clip)
                vl = torch.max((v - returns_n[idx]) ** 2, (v_clipped - returns_n[idx]) ** 2).mean()
                # Keep the action means inside the valid range.
                bound = torch.clamp(mean.abs() - 1.0, min=0.0).pow(2).sum(-1).mean()
                loss = pl + 0.5 * vl + 10.0 * bound
                if self.bc_obs is not None:
                    pick = torch.randint(0, self.bc_obs.shape[0], (bc_mb,))
                    bc = (self.actor(self.bc_obs[pick]) - self.bc_actions[pick]).pow(2).mean()
                    loss = loss + cfg.bc_weight * bc
                    log["bc_loss"] += float(bc.detach())
                if self.teacher is not None:
                    m = teacher_mask[idx]
                    sq = (mean - teacher_actions[idx]).pow(2).mean(-1)
                    teach = (sq * m).sum() / m.sum().clamp(min=1.0)
                    loss = loss + cfg.teacher_weight * teach
                    log["teacher_loss"] += float(teach.detach())
                self.opt.zero_grad(set_to_none=True)
                loss.backward()
                pl, vl = pl.detach(), vl.detach()
                nn.utils.clip_grad_norm_(list(self.actor.parameters()) + list(self.critic.parameters()),
                                         cfg.max_grad_norm)
                self.opt.step()
                d = self._disc_step(amp_policy[idx[:disc_mb]])
                for key, val in d.items():
                    log[key] += val
                log["policy_loss"] += pl.item()
                log["value_loss"] += vl.item()
                log["clip_frac"] += float(((ratio - 1).abs() > cfg.clip).float().mean())
                count += 1
        self._add_replay(amp_policy)
        # Normalisers move between iterations only, so each collection is one policy.
        self.actor.norm.update(obs)
        self.critic.norm.update(obs)
        return {**{k: v / count for k, v in log.items()},
                "style_reward": float(style.mean()), "is_weight": float(is_weight.mean()),
                **({"teacher_share": float(teacher_mask.mean())} if self.teacher is not None else {})}

    def _add_replay(self, amp: torch.Tensor) -> None:
        size = self.replay.shape[0]
        amp = amp[torch.randperm(amp.shape[0])[: size // 4]]
        idx = (self.replay_next + torch.arange(amp.shape[0])) % size
        self.replay[idx] = amp
        self.replay_next = int((self.replay_next + amp.shape[0]) % size)
        self.replay_fill = min(size, self.replay_fill + amp.shape[0])

    def _disc_step(self, amp_policy: torch.Tensor) -> dict:
        cfg = self.cfg
        m = amp_policy.shape[0]
        if self.replay_fill > 0:
            half = m // 2
            rep = self.replay[torch.randint(0, self.replay_fill, (m - half,))]
            amp_policy = torch.cat([amp_policy[:half], rep], 0)
        demo = self.demo[torch.randint(0, self.demo.shape[0], (m,))]
        demo = self.disc.with_instance_noise(demo, cfg.disc_input_noise)
        amp_policy = self.disc.with_instance_noise(amp_policy, cfg.disc_input_noise)
        loss, d_demo, d_pol, gp = discriminator_loss(self.disc, demo, amp_policy, cfg, self._autocast)
        self.disc_opt.zero_grad(set_to_none=True)
        loss.backward()
        self.disc_opt.step()
        return {"disc_loss": float(loss.detach()), "disc_demo": float(d_demo.detach().mean()),
                "disc_policy": float(d_pol.detach().mean()), "grad_penalty": float(gp.detach())}

    # -- the loop -----------------------------------------------------------------------
    def train(self, iterations: int | None = None, hours: float | None = None,
              on_checkpoint=None) -> None:
        """Train until `iterations` or `hours` run out, or SIGTERM/SIGINT arrives; the
        loop then finishes its iteration and writes the checkpoint."""
        import signal

        stop = {"now": False}

        def _request_stop(signum, frame):
            stop["now"] = True

        previous = {sig: signal.signal(sig, _request_stop) for sig in (signal.SIGTERM, signal.SIGINT)}
        deadline = time.time() + hours * 3600 if hours else math.inf
        try:
            self._loop(iterations, deadline, stop, on_checkpoint)
            self._finish_pending()
        finally:
            for sig, handler in previous.items():
                signal.signal(sig, handler)
        self.save()
        if on_checkpoint:
            on_checkpoint(self)

    def _acting_copy(self) -> tuple[Actor, Critic]:
        """Frozen copies of the actor and critic for a collection that runs while the
        learner updates the originals."""
        return copy.deepcopy(self.actor), copy.deepcopy(self.critic)

    def _iterate(self) -> tuple[dict, float, float]:
        """One iteration: (stats, collect seconds, update seconds). In overlap mode the
        update (of the batch collected last time) runs in a thread beside the
        collection, and the update seconds are how long the collection then waited."""
        if not self.cfg.overlap_collection:
            t0 = time.time()
            stats = self.collect(self.buffers[0], self.actor, self.critic)
            t1 = time.time()
            stats.update(self.update(self.buffers[0]))
            return stats, t1 - t0, time.time() - t1
        pending, filling = self._pending, self.buffers[self.iteration % 2]
        acting = self._acting_copy()
        learned: dict = {}

        def learn() -> None:
            try:
                learned["stats"] = self.update(pending)
            except BaseException as error:  # re-raised in the loop's thread
                learned["error"] = error

        learner = threading.Thread(target=learn) if pending is not None else None
        if learner is not None:
            learner.start()
        t0 = time.time()
        stats = self.collect(filling, *acting)
        t1 = time.time()
        if learner is not None:
            learner.join()
            if "error" in learned:
                raise learned["error"]
            stats.update(learned["stats"])
        self._pending = filling
        return stats, t1 - t0, time.time() - t1

    def _finish_pending(self) -> None:
        """Learn from the batch an overlapped loop collected last, before saving."""
        if self._pending is not None:
            self.update(self._pending)
            self._pending = None

    def _loop(self, iterations, deadline, stop, on_checkpoint) -> None:
        last_ckpt = time.time()
        done_iters = 0
        while ((iterations is None or done_iters < iterations) and time.time() < deadline
               and not stop["now"]):
            t0 = time.time()
            stats, collect_s, update_s = self._iterate()
            t2 = time.time()
            self.iteration += 1
            done_iters += 1
            self.train_seconds += t2 - t0
            recent = self.finished_returns[-200:]
            stats.update({
                "iteration": self.iteration, "env_steps": self.env_steps,
                "episode_return": float(np.mean(recent)) if recent else float("nan"),
                "episode_length": float(np.mean(self.finished_lens[-200:])) if recent else float("nan"),
                "env_steps_per_s": self.cfg.horizon * self.cfg.num_envs / (t2 - t0),
                "collect_s": collect_s, "update_s": update_s, "wall_hours": self.train_seconds / 3600,
                "lr": self.lr, "action_std": float(self._std().detach().mean()),
            })
            self.finished_returns = self.finished_returns[-200:]
            self.finished_lens = self.finished_lens[-200:]
            self._log(stats)
            if time.time() - last_ckpt > self.cfg.checkpoint_minutes * 60:
                self._finish_pending()
                self.save()
                if on_checkpoint:
                    on_checkpoint(self)
                last_ckpt = time.time()

    def _log(self, stats: dict) -> None:
        path = self.run_dir / "log.jsonl"
        with open(path, "a") as f:
            f.write(json.dumps({k: (round(v, 5) if isinstance(v, float) else v) for k, v in stats.items()}) + "\n")
        if self.iteration % 10 == 0 or self.iteration <= 3:
            # An overlapped loop's first iteration has collected but not learned yet.
            learned = lambda key: stats.get(key, math.nan)
            print(f"it {stats['iteration']:5d} steps {stats['env_steps']:>11,d} "
                  f"task {stats['task_reward']:.3f} style {learned('style_reward'):.3f} "
                  f"succ {stats['success']:.3f} ep_len {stats['episode_length']:.1f} "
                  f"D(demo) {learned('disc_demo'):.2f} D(pol) {learned('disc_policy'):.2f} "
                  f"kl {learned('kl'):.3f} lr {stats['lr']:.1e} std {stats['action_std']:.3f} "
                  f"sps {stats['env_steps_per_s']:.0f} (collect {stats['collect_s']:.2f}s "
                  f"update {stats['update_s']:.2f}s)", flush=True)

    # -- persistence ----------------------------------------------------------------------
    def save(self, path: Path | None = None) -> Path:
        """Small checkpoint: weights and normalisers (no optimiser moments), at a fixed path."""
        path = Path(path or self.run_dir / "checkpoint.pt")
        tmp = path.with_suffix(".tmp")
        torch.save({
            "config": asdict(self.cfg), "iteration": self.iteration, "env_steps": self.env_steps,
            "train_seconds": self.train_seconds, "lr": self.lr,
            "actor": self.actor.state_dict(), "critic": self.critic.state_dict(),
            "disc": self.disc.state_dict(), **self.checkpoint_extra,
        }, tmp)
        tmp.replace(path)
        return path

    def init_actor_from(self, path: Path, shared_dim: int) -> None:
        """Start this actor from another task's trained actor (e.g. sit from follow).

        The first `shared_dim` inputs (the character state) mean the same in both
        tasks: their input weights and normaliser statistics are copied; this task's
        own goal inputs start with zero weight, so the new policy begins as the old one
        seeing its average goal (walking), and learns to use the new goal from there.
        """
        src = torch.load(path, weights_only=False)["actor"]
        dst = self.actor.state_dict()
        with torch.no_grad():
            for name, value in src.items():
                if name not in dst:
                    continue
                if name == "net.0.weight":
                    dst[name].zero_()
                    dst[name][:, :shared_dim] = value[:, :shared_dim]
                elif name.startswith("norm.") and value.ndim == 1:
                    dst[name][:shared_dim] = value[:shared_dim]
                elif dst[name].shape == value.shape:  # hidden layers, log_std, norm.count
                    dst[name].copy_(value)
                else:
                    raise ValueError(f"actor parameter {name}: {tuple(value.shape)} in {path}, "
                                     f"{tuple(dst[name].shape)} here")
        self.actor.load_state_dict(dst)

    def load(self, path: Path | None = None, discriminator: bool = True) -> None:
        """`discriminator=False` keeps this trainer's fresh discriminator (the
        reference set changed since the checkpoint)."""
        ckpt = torch.load(path or self.run_dir / "checkpoint.pt", weights_only=False)
        actor_state = dict(ckpt["actor"])
        actor_state.setdefault("log_std", self.actor.log_std.detach().clone())  # older checkpoints
        self.actor.load_state_dict(actor_state)
        self.critic.load_state_dict(ckpt["critic"])
        if discriminator:
            self.disc.load_state_dict(ckpt["disc"])
        self.iteration = ckpt["iteration"]
        self.env_steps = ckpt["env_steps"]
        self.train_seconds = ckpt.get("train_seconds", 0.0)
        self.lr = ckpt.get("lr", self.cfg.lr)
