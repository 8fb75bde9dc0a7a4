"""Training-loop throughput: env-steps/s of the full AMP+PPO loop (collect + learn)
beside the bare physics + observation rate of the same environments, for the
learner as configured today (`AmpPpoConfig()`) and for the pre-overlap baseline
(sequential collect then learn, discriminator and BC steps on the whole PPO
minibatch), in one run.

    .venv/bin/python bench/bench_train.py [--task sit] [--iterations 10] [--envs 512]
        [--set overlap_collection=false ...] [--recipe training/recipes/sit.toml]

`--set KEY=VALUE` changes a field of the configured learner (TOML values). The sit
and get-up envs each hold one furniture object; their models are stepped in groups
of equal mjData layout (training/env.py), and `layout_groups` says how many.

Run it on an otherwise idle machine; the figures go in the README.
"""
from __future__ import annotations

import argparse
import json
import tempfile
import time
import tomllib
from dataclasses import replace
from pathlib import Path

import numpy as np

# The loop before session 25: collection then learning in turn, two epochs of four
# minibatches, the discriminator and behaviour-cloning terms on the whole minibatch,
# the discriminator's gradient penalty on every reference sample, the discriminator
# in float32.
BASELINE = dict(overlap_collection=False, disc_minibatch=0, bc_minibatch=0, torch_threads=1,
                epochs=2, minibatches=4, disc_gp_samples=0, disc_bf16=False)


def loop_rate(task: str, cfg, iterations: int, task_options: dict | None = None) -> float:
    from training.train import build_trainer

    with tempfile.TemporaryDirectory() as tmp:
        trainer = build_trainer(task, Path(tmp), cfg=cfg, task_options=task_options)
        trainer.train(iterations=2)  # warm-up
        t0 = time.perf_counter()
        trainer.train(iterations=iterations)
        dt = time.perf_counter() - t0
        trainer.env.close()
    return iterations * cfg.horizon * cfg.num_envs / dt


def physics_rate(task: str, cfg, seconds: float = 5.0, task_options: dict | None = None) -> tuple[float, int]:
    """Env-steps/s of the same envs stepped with zero actions: physics, observations,
    rewards and resets, no policy."""
    from training.train import build_trainer

    with tempfile.TemporaryDirectory() as tmp:
        env = build_trainer(task, Path(tmp), cfg=cfg, task_options=task_options).env
        rng = np.random.default_rng(0)
        state = env.initial_state(rng)
        action = np.zeros((cfg.num_envs, 28))
        steps = 0
        t0 = time.perf_counter()
        while time.perf_counter() - t0 < seconds:
            state, _ = env.step(rng, state, action)
            steps += cfg.num_envs
        rate = steps / (time.perf_counter() - t0)
        groups = len(getattr(env, "_groups", [0]))
        env.close()
    return rate, groups


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--iterations", type=int, default=10)
    parser.add_argument("--envs", type=int, default=512)
    parser.add_argument("--task", choices=["follow", "sit", "getup"], default="sit")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--recipe", help="the task options of this recipe's [task] (e.g. training/recipes/sit.toml: "
                        "the shipped policy's furniture families and terms); default: the task's defaults")
    args = parser.parse_args()

    import mujoco

    from training.ppo_amp import AmpPpoConfig

    changes = {k: v for item in args.set for k, v in tomllib.loads(item).items()}
    configured = replace(AmpPpoConfig(num_envs=args.envs), **changes)
    baseline = replace(AmpPpoConfig(num_envs=args.envs), **BASELINE)
    task_options = None
    if args.recipe:
        from training.train import load_recipe

        task_options = load_recipe(args.task, args.recipe).values["task"]
    physics, groups = physics_rate(args.task, configured, task_options=task_options)
    result = {"bench": "train_loop", "task": args.task, "recipe": args.recipe, "mujoco": mujoco.__version__,
              "layout_groups": groups, "envs": args.envs,
              "physics_plus_obs_env_steps_per_s": round(physics)}
    # Alternated, so that a change in the machine's load shows as a spread.
    rates = {"baseline": [], "configured": []}
    for _ in range(2):
        for name, cfg in (("baseline", baseline), ("configured", configured)):
            rates[name].append(loop_rate(args.task, cfg, args.iterations, task_options))
    for name, values in rates.items():
        result[f"{name}_env_steps_per_s"] = [round(v) for v in values]
        result[f"{name}_over_physics"] = round(max(values) / physics, 3)
    result["configured"] = {k: getattr(configured, k) for k in
                            ("overlap_collection", "disc_minibatch", "bc_minibatch", "torch_threads",
                             "epochs", "minibatches", "disc_gp_samples", "disc_bf16")}
    print(json.dumps(result))


if __name__ == "__main__":
    main()
