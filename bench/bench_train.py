"""Training-loop throughput: env-steps/s of the full AMP+PPO loop (collect + learn)
beside the bare physics + observation rate of the same environments.

    .venv/bin/python bench/bench_train.py [--task sit] [--iterations 5] [--envs 512]

The sit and get-up envs each hold one furniture object; their models are stepped in
groups of equal mjData layout (training/env.py), and `layout_groups` says how many.

Run it on an otherwise idle machine; the figures go in the README.
"""
from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--iterations", type=int, default=5)
    parser.add_argument("--envs", type=int, default=512)
    parser.add_argument("--task", choices=["follow", "sit", "getup"], default="sit")
    args = parser.parse_args()

    from training.ppo_amp import AmpPpoConfig
    from training.train import build_trainer

    cfg = AmpPpoConfig(num_envs=args.envs)
    with tempfile.TemporaryDirectory() as tmp:
        trainer = build_trainer(args.task, Path(tmp), cfg=cfg)
        env = trainer.env
        # Bare physics + observations: the same envs stepped with zero-noise actions.
        rng = np.random.default_rng(0)
        state = env.initial_state(rng)
        action = np.zeros((args.envs, 28))
        steps = 0
        t0 = time.perf_counter()
        while time.perf_counter() - t0 < 5.0:
            state, _ = env.step(rng, state, action)
            steps += args.envs
        physics_rate = steps / (time.perf_counter() - t0)
        trainer.train(iterations=1)  # warm-up
        t0 = time.perf_counter()
        trainer.train(iterations=args.iterations)
        dt = time.perf_counter() - t0
        loop_rate = args.iterations * cfg.horizon * cfg.num_envs / dt
        env.close()
    import mujoco

    result = {"bench": "train_loop", "task": args.task, "mujoco": mujoco.__version__,
              "layout_groups": len(getattr(env, "_groups", [0])), "envs": args.envs, "full_loop_env_steps_per_s": round(loop_rate),
              "physics_plus_obs_env_steps_per_s": round(physics_rate),
              "loop_over_physics": round(loop_rate / physics_rate, 3)}
    print(json.dumps(result))


if __name__ == "__main__":
    main()
