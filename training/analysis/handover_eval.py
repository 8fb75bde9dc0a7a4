"""Sit, get up and walk away, through the service's own pipeline.

    python -m training.analysis.handover_eval --trials 150 --seed 11 [--models DIR] [--getup-settle S] [--json]

The policy evals (training.evaluate) score each policy alone; the service chains
them, and a chain fails where one policy hands the character to the next in a
state the next never met in training (examples/living_room with the 136.4M sit
checkpoint: the walk after a get-up spun round and fell). Each trial here is one
`worker.pipeline.run_job`: a scene with one test-split chair, stool or sofa at a
random yaw, the character standing 1.5-3.5 m away at a random bearing and heading,
and the instruction "sit on it, then walk to a point 2.5 m from it" at a random
bearing (the scheduler inserts the get-up). Reported: the chain's success and, for
the trials that failed, which step failed (walk to the seat, sit, get up, stand, walk away).
"""
from __future__ import annotations

import argparse
import json
import math
import sys
from collections import Counter
from pathlib import Path

import numpy as np

from simulation import furniture as F
from services.schemas import Instruction, JobOptions, Scene

ROOM = 8.0  # m, square planning bounds with the object at their centre
OBJECTS_PER_KIND = 10  # the evaluation's test objects (training.evaluate uses the same)


def trial_job(i: int, seed: int) -> tuple[Scene, Instruction, str]:
    """Scene and instruction of trial `i`; also the object's kind."""
    rng = np.random.default_rng([seed, i])
    kind = F.KINDS[i % len(F.KINDS)]
    sample = F.furniture_split("test", OBJECTS_PER_KIND, kind=kind)[(i // len(F.KINDS)) % OBJECTS_PER_KIND]
    centre = np.array([ROOM / 2, ROOM / 2])
    yaw = float(rng.uniform(-180.0, 180.0))
    start_bearing, start_dist = rng.uniform(-math.pi, math.pi), rng.uniform(1.5, 3.5)
    start = centre + start_dist * np.array([math.cos(start_bearing), math.sin(start_bearing)])
    away_bearing = rng.uniform(-math.pi, math.pi)
    away = centre + 2.5 * np.array([math.cos(away_bearing), math.sin(away_bearing)])
    scene = Scene.model_validate({
        "objects": [{"id": "seat", "kind": kind, "pose": {"position": [*centre, 0.0], "yaw_deg": yaw},
                     "dims": sample.dims.to_dict()}],
        "character": {"position": [float(start[0]), float(start[1])],
                      "yaw_deg": float(rng.uniform(-180.0, 180.0))},
        "bounds": {"min": [0.0, 0.0], "max": [ROOM, ROOM]}})
    instruction = Instruction.model_validate({"actions": [
        {"do": "sit", "object": "seat"},
        {"do": "walk_to", "position": [float(away[0]), float(away[1])]}]})
    return scene, instruction, kind


def failed_step(metrics: dict) -> str | None:
    """The kind of the first step that did not succeed ("walk_to_seat", "sit",
    "getup", "stand" (the scheduler's stand after a get-up), "walk_away"), None
    when the chain succeeded."""
    if metrics.get("success"):
        return None
    steps = metrics.get("steps") or []
    for s in steps:
        if not s.get("success"):
            kind = s.get("kind", "?")
            if kind in ("walk", "follow"):
                return "walk_away" if s.get("action_index", 0) >= 1 else "walk_to_seat"
            return "stand" if kind == "idle" else kind
    return "other"


def handover_eval(trials: int, seed: int, models_dir: str | None = None) -> dict:
    from worker.pipeline import run_job
    from worker.policy import PolicySet

    policies = PolicySet.load(models_dir or "models")
    fails: Counter = Counter()
    by_kind: dict[str, list[bool]] = {k: [] for k in F.KINDS}
    falls = 0
    failures = []
    for i in range(trials):
        scene, instruction, kind = trial_job(i, seed)
        result = run_job(scene, instruction, JobOptions(formats=["json"]), policies=policies)
        where = failed_step(result.metrics)
        by_kind[kind].append(where is None)
        falls += bool(result.metrics.get("fell"))
        if where is not None:
            fails[where] += 1
            failures.append({"trial": i, "kind": kind, "failed_at": where, "reason": result.error})
    ok = sum(sum(v) for v in by_kind.values())
    return {"trials": trials, "success_rate": round(ok / max(trials, 1), 4), "fall_rate": round(falls / max(trials, 1), 4),
            "failed_at": dict(fails), "by_kind": {k: round(float(np.mean(v)), 4) for k, v in by_kind.items() if v},
            "failures": failures}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--trials", type=int, default=150)
    p.add_argument("--seed", type=int, default=11)
    p.add_argument("--models", default=None, help="models folder (default: models/)")
    p.add_argument("--getup-settle", type=float, default=None,
                   help="seconds the get-up holds inside its radius before the walk (default: the scheduler's)")
    p.add_argument("--json", action="store_true")
    a = p.parse_args(argv)
    if a.getup_settle is not None:
        from worker import scheduler

        scheduler.GETUP_SETTLE_S = a.getup_settle
    out = handover_eval(a.trials, a.seed, a.models)
    print(json.dumps(out) if a.json else "\n".join(f"{k}: {v}" for k, v in out.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
