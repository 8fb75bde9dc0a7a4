"""IET ablation: the sit policy trained on with interaction early termination off
and at 30, 60 and 90 steps, the same env-steps each, from one common checkpoint,
then evaluated on the held-out trials (the issue's 1-5 m, and from in front of the
seat).

    python -m training.analysis.iet_ablation --from training/runs/sit/checkpoint.pt \\
        --env-steps 1000000 --trials 512 -- --recipe training/recipes/sit.toml ...

Arguments after `--` go to every arm's `interscene train sit`. Each arm runs in
training/runs/iet_ablation/<arm>/ (its log.jsonl and stdout.log stay; the
checkpoint and ONNX are removed after the eval unless --keep); the table goes to
results.json and results.md there. A fine-tune ablation (every arm starts from a
policy trained with IET 30), not four runs from scratch: that is what the budget of
two cores allows.
"""
from __future__ import annotations

import argparse
import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import torch

from training.train import RUNS

ARMS = {"off": None, "30": 30, "60": 60, "90": 90}


def run_arm(arm: str, source: Path, out: Path, iterations: int, train_args: list[str]) -> subprocess.Popen:
    run_dir = out / arm
    run_dir.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(source, run_dir / "checkpoint.pt")
    for name in ("log.jsonl", "stdout.log"):
        (run_dir / name).unlink(missing_ok=True)
    cmd = [sys.executable, "-m", "interscene.cli", "train", "sit", "--resume", "--run-dir", str(run_dir),
           "--set", f"task.iet_steps={'none' if ARMS[arm] is None else ARMS[arm]}", "--iterations", str(iterations),
           "--no-export", *train_args]
    log = open(run_dir / "stdout.log", "w")
    log.write(" ".join(cmd[1:]) + "\n")
    log.flush()
    return subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT)


def evaluate_arm(run_dir: Path, trials: int, seed: int) -> dict:
    from training.evaluate import eval_interaction
    from training.export import export_actor
    from training.ppo_amp import load_actor
    from worker.policy import open_policy

    actor = load_actor(run_dir / "checkpoint.pt")
    onnx_path = run_dir / "sit.onnx"
    export_actor(actor, actor.net[0].weight.shape[1], onnx_path)
    policy = open_policy("sit", onnx_path, threads=2)
    ckpt = torch.load(run_dir / "checkpoint.pt", weights_only=False)
    return {"env_steps": ckpt["env_steps"], "iteration": ckpt["iteration"],
            "far": eval_interaction(policy, "sit", trials, seed),
            "front": eval_interaction(policy, "sit", trials, seed, front_start=True)}


def table(results: dict) -> str:
    rows = ["| IET | env-steps (start -> end) | 1-5 m: success | time s | error mm | falls "
            "| in front: success | time s | error mm | falls |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    arms = ([("start (the common checkpoint)", results["start"])] if "start" in results else []) + \
        list(results["arms"].items())
    for arm, r in arms:
        f, n = r["far"], r["front"]
        rows.append(f"| {arm} | {results['start_env_steps'] / 1e6:.1f}M -> {r['env_steps'] / 1e6:.1f}M "
                    f"| {f['success_rate']:.3f} | {f['exec_time_s']} | {f['error_mm']} | {f['fall_rate']:.3f} "
                    f"| {n['success_rate']:.3f} | {n['exec_time_s']} | {n['error_mm']} | {n['fall_rate']:.3f} |")
    return "\n".join(rows) + "\n"


def main(argv=None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    train_args = argv[argv.index("--") + 1:] if "--" in argv else []
    argv = argv[:argv.index("--")] if "--" in argv else argv
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--from", dest="source", default=str(RUNS / "sit" / "checkpoint.pt"))
    p.add_argument("--env-steps", type=int, default=1_000_000, help="per arm")
    p.add_argument("--trials", type=int, default=512)
    p.add_argument("--seed", type=int, default=11)
    p.add_argument("--parallel", type=int, default=2, help="arms trained at once")
    p.add_argument("--arms", nargs="+", default=list(ARMS), choices=list(ARMS))
    p.add_argument("--out", default=str(RUNS / "iet_ablation"))
    p.add_argument("--keep", action="store_true", help="keep each arm's checkpoint and ONNX")
    args = p.parse_args(argv)
    source, out = Path(args.source), Path(args.out)
    ckpt = torch.load(source, weights_only=False)
    per_iteration = ckpt["config"]["num_envs"] * ckpt["config"]["horizon"]
    iterations = math.ceil(args.env_steps / per_iteration)
    pending, running = list(args.arms), []
    while pending or running:
        while pending and len(running) < args.parallel:
            arm = pending.pop(0)
            running.append((arm, run_arm(arm, source, out, iterations, train_args)))
        arm, proc = running.pop(0)
        if proc.wait() != 0:
            raise SystemExit(f"arm {arm} failed: see {out / arm / 'stdout.log'}")
    results = {"source": str(source), "start_env_steps": ckpt["env_steps"], "iterations": iterations,
               "trials": args.trials, "seed": args.seed, "train_args": train_args, "arms": {}}
    start_dir = out / "start"  # the common checkpoint itself, for the row every arm moves from
    start_dir.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(source, start_dir / "checkpoint.pt")
    results["start"] = evaluate_arm(start_dir, args.trials, args.seed)
    shutil.rmtree(start_dir)
    for arm in args.arms:
        results["arms"][arm] = evaluate_arm(out / arm, args.trials, args.seed)
        print(arm, json.dumps(results["arms"][arm]), flush=True)
        if not args.keep:
            (out / arm / "checkpoint.pt").unlink()
            (out / arm / "sit.onnx").unlink()
    (out / "results.json").write_text(json.dumps(results, indent=1) + "\n")
    (out / "results.md").write_text(table(results))
    print(table(results))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
