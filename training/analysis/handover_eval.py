"""Sit, get up and walk away, through the service's own pipeline.

    python -m training.analysis.handover_eval --trials 150 --seed 11 [--models DIR] [--json]
    python -m training.analysis.handover_eval --family corner_sofa --trials 256 --seed 11 --json
    python -m training.analysis.handover_eval --family club_armchair --seat-height 0.30 --trials 40 --json

The policy evals (training.evaluate) score each policy alone; the service chains
them, and a chain fails where one policy hands the character to the next in a
state the next never met in training (examples/living_room with the 136.4M sit
checkpoint: the walk after a get-up spun round and fell). Each trial here is one
`worker.pipeline.run_job`: a scene with one test-split chair, stool or sofa at a
random yaw, the character standing 1.5-3.5 m away at a random bearing and heading,
and the instruction "sit on it, then walk to a point 2.5 m from it" at a random
bearing (the scheduler inserts the get-up). Reported: the chain's success and, for
the trials that failed, which step failed (walk to the seat, sit, get up, stand, walk away;
"refused": the job would be a 422 at submit).

With `--family F` the object is a held-out piece of an upholstered family
(simulation.upholstered's test split, the policy evals' pieces) sent as an OBJ mesh
object, as a user's would be, and the sit is on one of its seats at random
(`"seat": n`); the character starts 1.5-3.5 m out from the piece's footprint along
a random bearing and walks to a point 1.5 m out from it. Reported besides: the sit
step's success, time from the hand-over, error against the chosen seat and
penetration, as the service measures them (metrics.json's steps), by how that seat
stands to the piece's main one and by its height.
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
FAMILY_ROOM = 14.0  # m: a 3.2 m corner sofa with 3.5 m of floor round it
HEIGHT_BINS = (0.0, 0.35, 0.40, 0.45, 1.0)  # m, the family sit figures by seat height (0.35: the procedural lowest)


def _clear_of(half: np.ndarray, direction: np.ndarray, margin: float) -> float:
    """How far from a box's centre, along unit `direction` (the box's own frame),
    a point `margin` m outside its footprint of half-extents `half` lies."""
    return float(min(h / abs(d) for h, d in zip(half, direction) if abs(d) > 1e-9)) + margin


def family_trial_job(i: int, seed: int, family: str,
                     seat_height: float | None = None) -> tuple[Scene, Instruction, str, float]:
    """Trial `i` on a held-out piece of upholstered `family` (its seat top moved to
    `seat_height` when given): scene, instruction ("sit on seat n of it, walk
    away"), which seat ("centre", "off_centre" or "turned", as the policy evals
    break places down) and its height."""
    from simulation import upholstered as U
    from simulation.furniture import pose_points

    rng = np.random.default_rng([seed, i, 1])
    sample = U.upholstered_split("test", OBJECTS_PER_KIND, family=family)[i % OBJECTS_PER_KIND]
    piece = U.build_piece(family, {**sample.params, **({} if seat_height is None else {"seat_height": seat_height})})
    lo, hi = piece.visual.bounds[0, :2], piece.visual.bounds[1, :2]
    half, middle = (hi - lo) / 2, (hi + lo) / 2
    yaw = float(rng.uniform(-180.0, 180.0))
    centre = np.array([FAMILY_ROOM / 2, FAMILY_ROOM / 2])
    # the object frame's origin (under the main seat) placed so the footprint's middle is the room's centre
    position = centre - pose_points(np.array([[*middle, 0.0]]), [0.0, 0.0, 0.0], yaw)[0, :2]

    def clear_point(margin_lo: float, margin_hi: float) -> np.ndarray:
        bearing = rng.uniform(-math.pi, math.pi)
        local = np.array([math.cos(bearing - math.radians(yaw)), math.sin(bearing - math.radians(yaw))])
        r = _clear_of(half, local, rng.uniform(margin_lo, margin_hi))
        return centre + r * np.array([math.cos(bearing), math.sin(bearing)])

    start, away = clear_point(1.5, 3.5), clear_point(1.5, 1.5)
    seat = int(rng.integers(len(piece.seats)))
    place = piece.seats[seat]
    turned = abs(((place.facing_yaw_deg - piece.seat.facing_yaw_deg) + 180.0) % 360.0 - 180.0) > 1.0
    offset = np.hypot(place.center[0] - piece.seat.center[0], place.center[1] - piece.seat.center[1])
    where = "turned" if turned else ("off_centre" if offset > 0.05 else "centre")
    scene = Scene.model_validate({
        "objects": [U.mesh_object(piece, "piece", position=[float(position[0]), float(position[1]), 0.0], yaw_deg=yaw)],
        "character": {"position": [float(start[0]), float(start[1])], "yaw_deg": float(rng.uniform(-180.0, 180.0))},
        "bounds": {"min": [0.0, 0.0], "max": [FAMILY_ROOM, FAMILY_ROOM]}})
    instruction = Instruction.model_validate({"actions": [
        {"do": "sit", "object": "piece", "seat": seat},
        {"do": "walk_to", "position": [float(away[0]), float(away[1])]}]})
    return scene, instruction, where, float(place.height)


def seat_height_bin(height: float) -> str:
    lo, hi = next((lo, hi) for lo, hi in zip(HEIGHT_BINS, HEIGHT_BINS[1:]) if height < hi or hi == HEIGHT_BINS[-1])
    return f"{lo:.2f}-{hi:.2f} m"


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


def _sit_step(metrics: dict) -> dict | None:
    return next((st for st in metrics.get("steps") or [] if st.get("kind") == "sit"), None)


def handover_eval(trials: int, seed: int, models_dir: str | None = None, family: str | None = None,
                  seat_height: float | None = None) -> dict:
    from services.errors import InputError
    from worker.pipeline import run_job
    from worker.policy import PolicySet

    policies = PolicySet.load(models_dir or "models")
    fails: Counter = Counter()
    groups: dict[str, list[bool]] = {}
    sits: list[dict] = []
    falls = 0
    failures = []
    for i in range(trials):
        if family is None:
            scene, instruction, group = trial_job(i, seed)
            height = None
        else:
            scene, instruction, group, height = family_trial_job(i, seed, family, seat_height)
        try:
            result = run_job(scene, instruction, JobOptions(formats=["json"]), policies=policies)
            where, reason = failed_step(result.metrics), result.error
        except InputError as exc:  # what the API answers with a 422 at submit
            result, where, reason = None, "refused", exc.msg
        groups.setdefault(group, []).append(where is None)
        if result is not None:
            falls += bool(result.metrics.get("fell"))
            sit = _sit_step(result.metrics)
            if sit is not None and sit.get("status") is not None:
                sits.append({**sit, "group": group, "height": height})
        if where is not None:
            fails[where] += 1
            failures.append({"trial": i, "seat" if family else "kind": group, "failed_at": where, "reason": reason,
                             **({"seat_height_m": round(height, 3)} if height is not None else {})})
    ok = sum(sum(v) for v in groups.values())
    out = {"trials": trials, "success_rate": round(ok / max(trials, 1), 4), "fall_rate": round(falls / max(trials, 1), 4),
           "failed_at": dict(fails), ("by_seat" if family else "by_kind"): {k: round(float(np.mean(v)), 4)
                                                                             for k, v in sorted(groups.items())}}
    if family is not None:
        out = {"family": family, **out, "sit": _sit_figures(sits, trials)}
    return {**out, "failures": failures}


def _sit_figures(sits: list[dict], trials: int) -> dict:
    """The service's sit steps as the sit eval's figures: success over all trials (a
    chain that never reached its sit counts as a miss), and over the successful
    ones mean time from the hand-over, error against the chosen seat, and the
    deepest penetration of any sit."""
    done = [st for st in sits if st.get("success")]

    def mean(key: str, scale: float = 1.0) -> float | None:
        return round(float(np.mean([st[key] for st in done])) * scale, 3) if done else None

    def rates(label) -> dict:
        groups = sorted({label(st) for st in sits})
        return {g: round(float(np.mean([bool(st.get("success")) for st in sits if label(st) == g])), 4) for g in groups}

    return {"success_rate": round(len(done) / max(trials, 1), 4), "reached": len(sits),
            "time_s": mean("duration_s"), "error_mm": mean("final_root_target_distance_m", 1000.0),
            "max_penetration_m": round(max((st.get("max_penetration_m") or 0.0 for st in sits), default=0.0), 4),
            "by_seat": rates(lambda st: st["group"]), "by_height": rates(lambda st: seat_height_bin(st["height"]))}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--trials", type=int, default=150)
    p.add_argument("--seed", type=int, default=11)
    p.add_argument("--models", default=None, help="models folder (default: models/)")
    p.add_argument("--family", default=None, help="a held-out upholstered family (simulation.upholstered.FAMILIES)")
    p.add_argument("--seat-height", type=float, default=None,
                   help="--family: every piece with its seat top at this height (m)")
    p.add_argument("--json", action="store_true")
    a = p.parse_args(argv)
    out = handover_eval(a.trials, a.seed, a.models, a.family, a.seat_height)
    print(json.dumps(out) if a.json else "\n".join(f"{k}: {v}" for k, v in out.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
