"""How long the sit eval's walks must take, whatever the policy: a lower bound on exec time.

`python -m training.analysis.walk_bound --family chaise_sofa --json`: for the trials
`interscene eval sit` runs (same task, starts and seed), the length of the shortest
walk from each start to its seat that keeps clear of the piece's parts
(training.tasks.route_field, the sit reward's own way round), and the time a walk at
`--speed` m/s (the sit reward's target speed) needs to come within the eval's success
radius of the seat centre in the plane. The eval's exec time also counts the sitting
down (the root must come within that radius in 3D), so it is higher still.
"""
from __future__ import annotations

import argparse
import json

import numpy as np


def walk_bound(family: str | None, trials: int = 1024, seed: int = 11, speed: float | None = None) -> dict:
    from training.evaluate import EVAL_SEED_OFFSET, _start_trials, interaction_task, start_sides
    from training.tasks.route_field import RouteFields
    from training.tasks.sit import ROUTE_CLEARANCE, SUCCESS_RADIUS, TARGET_SPEED

    speed = TARGET_SPEED if speed is None else speed
    task = interaction_task("sit", 10.0, family=family)
    task.assignment_seed = EVAL_SEED_OFFSET + seed
    env, state, _obs, _rng, _steps = _start_trials(task, trials, seed, 10.0)  # as evaluate_interaction draws them
    start_xy, obj = state.qpos[:, :2].copy(), state.task["obj_index"].copy()
    env.close()
    centre, walled = task._route[0][obj], task._route[3][obj]
    straight = np.linalg.norm(start_xy - centre, axis=1)
    walk = np.where(walled, RouteFields.build(task.objects, ROUTE_CLEARANCE).sample(obj, start_xy), straight)
    seconds = np.maximum(walk - SUCCESS_RADIUS, 0.0) / speed
    sides = start_sides(task, obj, start_xy)
    by_start = {s: {"trials": int((sides == s).sum()), "walk_m": round(float(walk[sides == s].mean()), 2),
                    "straight_m": round(float(straight[sides == s].mean()), 2),
                    "walk_s": round(float(seconds[sides == s].mean()), 2)}
                for s in ("front", "side", "behind") if (sides == s).any()}
    return {"family": family, "trials": trials, "seed": seed, "speed_mps": speed,
            "walk_m": round(float(walk.mean()), 2), "straight_m": round(float(straight.mean()), 2),
            "walk_s": round(float(seconds.mean()), 2), "by_start": by_start}


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--family", default=None, help="a procedural kind or upholstered family; default: the main eval's")
    ap.add_argument("--trials", type=int, default=1024)
    ap.add_argument("--seed", type=int, default=11)
    ap.add_argument("--speed", type=float, default=None, help="m/s; default: the sit reward's target speed")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    out = walk_bound(args.family, args.trials, args.seed, args.speed)
    if args.json:
        print(json.dumps(out))
    else:
        print(f"{out['family'] or 'main eval'}: walk {out['walk_m']} m (straight {out['straight_m']} m), "
              f"{out['walk_s']} s at {out['speed_mps']} m/s; by start {out['by_start']}")


if __name__ == "__main__":
    main()
