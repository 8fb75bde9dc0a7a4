"""Does the training discriminator win because the motion differs, or because it
learns the reference set by heart? A fresh discriminator of the run's own recipe
(architecture, least-squares loss, gradient penalty, logit and weight decay, lr,
`disc_input_noise`) is trained on 80 % of the reference transitions (a contiguous
fifth is held out, so neighbouring frames do not leak) against policy transitions
from the run's own training rollouts (exploration noise included, as the
discriminator sees them), and scored on

- the reference transitions it trained on, the held-out ones, and held-out policy
  transitions: mean D and the style reward (1 - (D - 1)^2 / 4, clipped at 0).

Held-out reference scored far below the trained-on reference is memorisation; held
out reference far above policy is a real difference in the motion.

    python -m training.analysis.disc_holdout TASK --checkpoint C --recipe R
        [--steps 10000] [--noise 0 0.5 1.0] [--iterations 4] [--json]
"""
from __future__ import annotations

import argparse
import json
import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np


def policy_transitions(task: str, checkpoint: Path, recipe: str, iterations: int, num_envs: int = 256):
    """(reference, policy) AMP transitions: the run's demo set and `iterations`
    batches of its training rollouts (after one batch to leave the reset states)."""
    import torch

    from training.train import build_trainer, load_recipe, run_config

    rec = load_recipe(task, recipe)
    cfg = replace(run_config(checkpoint, rec.values["ppo"]), num_envs=num_envs)
    trainer = build_trainer(task, Path(tempfile.mkdtemp()), cfg=cfg, task_options=rec.values["task"])
    trainer.load(checkpoint)
    s = trainer.buffers[0]
    batches = []
    with torch.no_grad():
        for it in range(iterations + 1):
            trainer.collect(s, trainer.actor, trainer.critic)
            if it:
                batches.append(s.amp_obs.reshape(-1, s.amp_obs.shape[-1]).clone())
    trainer.env.close()
    return trainer.demo.clone(), torch.cat(batches), cfg


def holdout_scores(demo, policy, cfg, steps: int, noise: float, seed: int = 0, minibatch: int = 512) -> dict:
    import torch

    from training.ppo_amp import Discriminator, discriminator_loss

    gen = torch.Generator().manual_seed(seed)
    n = len(demo)
    held = torch.zeros(n, dtype=torch.bool)
    held[2 * n // 5:3 * n // 5] = True  # the middle fifth
    d_train, d_held = demo[~held], demo[held]
    perm = torch.randperm(len(policy), generator=gen)
    p_train, p_held = policy[perm[: 4 * len(policy) // 5]], policy[perm[4 * len(policy) // 5:]]
    torch.manual_seed(seed)
    disc = Discriminator(demo.shape[1], cfg.disc_hidden, demo.mean(0).numpy(), demo.std(0).numpy())
    opt = torch.optim.Adam(disc.parameters(), lr=cfg.disc_lr)
    for _ in range(steps):
        a = d_train[torch.randint(0, len(d_train), (minibatch,), generator=gen)]
        b = p_train[torch.randint(0, len(p_train), (minibatch,), generator=gen)]
        a = disc.with_instance_noise(a, noise, gen)
        b = disc.with_instance_noise(b, noise, gen)
        loss = discriminator_loss(disc, a, b, cfg)[0]
        opt.zero_grad(set_to_none=True)
        loss.backward()
        opt.step()
    out = {"noise": noise, "steps": steps}
    with torch.no_grad():
        for name, x in (("reference_trained", d_train), ("reference_held_out", d_held), ("policy_held_out", p_held)):
            out[f"D_{name}"] = round(float(disc(x).mean()), 3)
            out[f"reward_{name}"] = round(float(disc.style_reward(x).mean()), 3)
    return out


def main(argv: list[str] | None = None) -> int:
    import torch

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("task", choices=("follow", "sit", "getup"))
    ap.add_argument("--checkpoint", required=True, type=Path)
    ap.add_argument("--recipe", required=True)
    ap.add_argument("--steps", type=int, default=10_000)
    ap.add_argument("--noise", type=float, nargs="+", default=[0.0, 0.5, 1.0])
    ap.add_argument("--iterations", type=int, default=4)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    torch.set_num_threads(1)
    demo, policy, cfg = policy_transitions(a.task, a.checkpoint, a.recipe, a.iterations)
    rows = [holdout_scores(demo, policy, cfg, a.steps, noise) for noise in a.noise]
    result = {"task": a.task, "checkpoint": str(a.checkpoint), "reference_transitions": len(demo),
              "policy_transitions": len(policy), "rows": rows}
    if a.json:
        print(json.dumps(result))
    else:
        print(f"{a.task}: {len(demo)} reference, {len(policy)} policy transitions")
        for r in rows:
            print(f"  noise {r['noise']:.2f}: D reference trained-on {r['D_reference_trained']:+.2f}, held out "
                  f"{r['D_reference_held_out']:+.2f}, policy {r['D_policy_held_out']:+.2f}; reward held-out "
                  f"reference {r['reward_reference_held_out']:.2f}, policy {r['reward_policy_held_out']:.2f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
