"""`interscene eval follow|sit|getup --trials N --seed S --json`.

Runs the exported ONNX policy (what the worker ships, through onnxruntime) on held-out
trials, all trials batched in one environment stepped across both cores. The last
line printed is one JSON object with the task's figures.
"""
from __future__ import annotations

import argparse
import json
import math
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

from simulation import humanoid as H
from training.export import MODELS_DIR
from worker.policy import open_policy

# Seeds at or above this offset are never used for training episodes.
EVAL_SEED_OFFSET = 1_000_003
HANDOVER_EVAL_S = 8.0  # follow trials from a get-up hand-over: the stand and the walk away


def _model_path(task: str, model: str | None) -> Path:
    if model:
        return Path(model)
    manifest = json.loads((MODELS_DIR / "manifest.json").read_text())
    if task not in manifest["policies"]:
        raise SystemExit(f"no {task} policy in models/manifest.json")
    return MODELS_DIR / manifest["policies"][task]["file"]


def _start_trials(task, trials: int, seed: int, seconds: float):
    """The held-out trials of `task` as one batched env from standing/seated starts:
    (env, state, first observations, rng, control steps to run)."""
    from training.env import BatchedEnv
    from training.motion_lib import MotionLibrary

    rng = np.random.default_rng(EVAL_SEED_OFFSET + seed)
    env = BatchedEnv(task, MotionLibrary.from_dir(tags=("idle",)), trials)
    state = env.initial_state(rng)
    return env, state, env.observe(state), rng, int(round(seconds / H.CONTROL_DT))


# The reference clips each task's motion is measured against (simulation.motion_quality).
REFERENCE_TAGS = {"follow": "locomotion", "sit": "sit", "getup": "getup"}


class TrialRecorder:
    """Each trial's root-and-joint positions, frame by frame, until it ends (a reset
    state after a fall or a hand-over is never recorded)."""

    def __init__(self, qpos0: np.ndarray, steps: int):
        self.qpos = np.empty((steps + 1,) + qpos0.shape, dtype=np.float32)
        self.qpos[0] = qpos0
        self.frames = np.ones(len(qpos0), dtype=np.int64)
        self.k = 0

    def add(self, qpos: np.ndarray, live: np.ndarray) -> None:
        self.k += 1
        self.qpos[self.k] = qpos
        self.frames[live] = self.k + 1

    def sequences(self) -> list[np.ndarray]:
        return [self.qpos[: f, i] for i, f in enumerate(self.frames)]


def motion_figures(task_name: str, recorder: TrialRecorder) -> dict:
    """The motion-quality figures of the trials and, beside them, of the task's
    reference clips (their floor), computed by the same code."""
    from simulation.motion_quality import motion_quality
    from training.motion_lib import MotionLibrary

    walking = task_name == "follow"
    clips = MotionLibrary.from_dir(tags=(REFERENCE_TAGS[task_name],)).motions
    return {"motion": motion_quality(recorder.sequences(), H.CONTROL_DT, walking=walking),
            "motion_reference": motion_quality([m.qpos for m in clips], 1.0 / clips[0].fps, walking=walking)}


def follow_task(seconds: float, handover_db: str | None = None):
    """Held-out follow trials: trajectories from seeds training never draws, from standing;
    with `handover_db`, from get-up hand-over states on the test objects
    (`python -m training.handover_states --split test`), standing and walking away
    as the service does after a get-up."""
    from training.tasks.follow import FollowTask

    task = FollowTask(handover_db=handover_db, handover_share=1.0 if handover_db else 0.0)
    return replace(task, episode_s=seconds + 1.0, fail_distance=np.inf)


def family_objects(family: str | None) -> dict:
    """The held-out objects of one family as SitTask options: a procedural kind
    (simulation.furniture.KINDS) alone, as today's eval has it, or an upholstered
    family's test pieces (simulation.upholstered), every place a trial object."""
    from simulation import furniture as F
    from simulation import upholstered as U
    from training.tasks.sit import TEST_OBJECTS_PER_KIND

    if family is None:
        return {}
    if family in F.KINDS:
        return {"kinds": (family,)}
    if family in U.FAMILIES:
        return {"kinds": (), "families": (family,), "pieces_per_family": TEST_OBJECTS_PER_KIND}
    raise ValueError(f"unknown family {family!r}; expected one of {', '.join(F.KINDS + U.FAMILIES)}")


def interaction_task(task_name: str, seconds: float, start_distance: tuple[float, float] = (1.0, 5.0),
                     front_start: bool = False, seated_db: str | None = None, seat_places: bool = False,
                     family: str | None = None, target_offset: float | None = None):
    """Held-out sit / get-up trials: each a random test object (never trained on);
    sit trials start standing `start_distance` m from it (the issue's 1-5 m), or with
    `front_start` just in front of its seat at any heading (SitTask.front_start_m),
    where the service's walk hands over to the sit policy; with `seat_places` every
    place of a sofa is a trial object of its own, measured against that place; with
    `family` the objects are that family's alone (`family_objects`); with
    `target_offset` (sit) the root target is this far above the seat top instead of
    the service's. Get-up trials start from the seated clip frames aligned to the
    object or, with `seated_db`, from the sit policy's seated states on it
    (`python -m training.seated_poses --split test`)."""
    from training.tasks.sit import TEST_OBJECTS_PER_KIND, GetUpTask, SitTask

    objects = family_objects(family)
    if task_name == "sit":
        task = SitTask(split="test", objects_per_kind=TEST_OBJECTS_PER_KIND, iet_steps=None, clip_init_prob=0.0,
                       episode_s=seconds + 1.0, start_distance=tuple(start_distance),
                       front_start_share=1.0 if front_start else 0.0, seat_places=seat_places, **objects,
                       **({} if target_offset is None else {"target_offset": float(target_offset)}))
    else:
        task = GetUpTask(split="test", objects_per_kind=TEST_OBJECTS_PER_KIND, iet_steps=None, episode_s=seconds + 1.0,
                         seated_db=seated_db, seat_places=seat_places, **objects)
    task.assignment_seed = EVAL_SEED_OFFSET  # the trial -> object draw
    return task


def eval_follow(policy, trials: int, seed: int, seconds: float = 20.0, handover_db: str | None = None,
                keep_sequences: bool = False) -> dict:
    """With `keep_sequences`, the result also holds each trial's qpos frames under
    "sequences" (for training.style_score; not JSON)."""
    task = follow_task(seconds, handover_db)
    env, state, obs, rng, steps = _start_trials(task, trials, seed, seconds)
    active = np.ones(trials, dtype=bool)
    fell = np.zeros(trials, dtype=bool)
    max_err = np.zeros(trials)
    err_sum = np.zeros(trials)
    err_n = np.zeros(trials)
    recorder = TrialRecorder(state.qpos, steps)
    for _ in range(steps):
        # Where the trajectory says the root should be once this step is taken.
        target = task.target_now(state.task, state.steps + 1)
        state, out = env.step(rng, state, policy(obs))
        obs = out.obs
        ended = out.terminated | out.truncated
        live = active & ~ended  # an ended trial's state was reset: don't read it
        recorder.add(state.qpos, live)
        err = np.linalg.norm(state.qpos[:, 0:2] - target, axis=1)
        max_err[live] = np.maximum(max_err[live], err[live])
        err_sum[live] += err[live]
        err_n[live] += 1
        fell |= active & out.terminated
        active &= ~ended
    env.close()
    success = ~fell & (max_err <= 0.5)
    return {"task": "follow", "trials": trials, "success_rate": round(float(success.mean()), 4),
            "mean_error_m": round(float(err_sum.sum() / max(err_n.sum(), 1)), 4),
            "fall_rate": round(float(fell.mean()), 4), **motion_figures("follow", recorder),
            **({"sequences": recorder.sequences()} if keep_sequences else {})}


def analysis_parser(description: str) -> argparse.ArgumentParser:
    """The command line of a motion analysis over an eval's rollouts (training.analysis)."""
    p = argparse.ArgumentParser(description=description)
    p.add_argument("task", choices=("follow", "sit", "getup"))
    p.add_argument("--model", default=None, help="ONNX policy (default: the shipped one)")
    p.add_argument("--trials", type=int, default=128)
    p.add_argument("--seed", type=int, default=11)
    p.add_argument("--seated-db", default=None, help="getup: start from these seated states")
    p.add_argument("--json", action="store_true")
    return p


def rollouts_beside_reference(task_name: str, model: str | None, trials: int, seed: int,
                              seated_db: str | None = None) -> tuple[dict, list]:
    """The eval of `task_name`'s policy (`model`, default the shipped one) with every
    trial's frames kept (the result's "sequences") and the task's reference clips:
    what the motion analyses compare."""
    from training.motion_lib import MotionLibrary

    policy = open_policy(task_name, _model_path(task_name, model), threads=2)
    if task_name == "follow":
        result = eval_follow(policy, trials, seed, keep_sequences=True)
    else:
        result = eval_interaction(policy, task_name, trials, seed, seated_db=seated_db, keep_sequences=True)
    return result, MotionLibrary.from_dir(tags=(REFERENCE_TAGS[task_name],)).motions


def _max_object_penetration(env, state) -> np.ndarray:
    """Deepest contact of the character into an object geom, per env (metres >= 0)."""
    import mujoco

    depth = np.zeros(env.num_envs)
    for i, model in enumerate(env.models):
        data = env.scratch_data(i)
        data.qpos[:] = state.qpos[i]
        data.qvel[:] = state.qvel[i]
        mujoco.mj_forward(model, data)
        for c in data.contact[: data.ncon]:
            if model.geom_bodyid[c.geom1] == 0 and model.geom_bodyid[c.geom2] == 0:
                continue
            names = (model.geom(c.geom1).name, model.geom(c.geom2).name)
            if any(n.startswith("obj:") for n in names):
                depth[i] = max(depth[i], -c.dist)
    return depth


def eval_interaction(policy, task_name: str, trials: int, seed: int, seconds: float = 10.0,
                     penetration_every: int = 5, start_distance: tuple[float, float] = (1.0, 5.0),
                     front_start: bool = False, seated_db: str | None = None,
                     keep_sequences: bool = False, seat_places: bool = False, family: str | None = None,
                     target_offset: float | None = None) -> dict:
    """Sit: a random test object 1-5 m away at a random orientation, character standing.
    Get-up: a seated start on a test object. Success: root within 20 cm of the target,
    without a fall. A sit trial runs its full time (in the service the sit policy also
    holds the seated pose); a get-up trial ends, as the service hands over to the
    walker, once the root has stayed within the radius for the scheduler's hold time."""
    from training.tasks.sit import SUCCESS_RADIUS
    from worker import scheduler

    task = interaction_task(task_name, seconds, start_distance, front_start, seated_db, seat_places, family,
                            target_offset)
    task.assignment_seed = EVAL_SEED_OFFSET + seed  # each trial: a random test object
    env, state, obs, rng, steps = _start_trials(task, trials, seed, seconds)
    start_xy = state.qpos[:, :2].copy()
    obj_index = state.task["obj_index"].copy()
    start_target = (state.task["target"] if "target" in state.task else task.object_arrays(obj_index)[3]).copy()
    final_root = np.full((trials, 3), np.nan)
    active = np.ones(trials, dtype=bool)
    fell = np.zeros(trials, dtype=bool)
    first_success = np.full(trials, np.nan)
    held = np.zeros(trials, dtype=np.int64)
    hand_over = int(round(scheduler.GETUP_SETTLE_S / H.CONTROL_DT)) if task_name == "getup" else None
    final_err = np.full(trials, np.nan)
    max_pen = np.zeros(trials)
    max_pen_at = np.full(trials, np.nan)  # when each trial's deepest contact happened (s)
    recorder = TrialRecorder(state.qpos, steps)
    for k in range(steps):
        state, out = env.step(rng, state, policy(obs))
        obs = out.obs
        ended = out.terminated | out.truncated
        live = active & ~ended
        recorder.add(state.qpos, live)
        _, _, _, target = task.object_arrays(state.task["obj_index"])
        if "target" in state.task:
            target = state.task["target"]
        err = np.linalg.norm(target - state.qpos[:, 0:3], axis=1)
        hit = live & (err < SUCCESS_RADIUS) & np.isnan(first_success)
        first_success[hit] = (k + 1) * H.CONTROL_DT
        final_err[live] = err[live]
        final_root[live] = state.qpos[live, :3]
        if k % penetration_every == 0:
            pen = _max_object_penetration(env, state)
            deeper = live & (pen > max_pen)
            max_pen[deeper] = pen[deeper]
            max_pen_at[deeper] = (k + 1) * H.CONTROL_DT
        fell |= active & out.terminated
        active &= ~ended
        held = np.where(live & (err < SUCCESS_RADIUS), held + 1, 0)
        if hand_over is not None:
            active &= ~(held >= hand_over)
        if not active.any():
            break
    env.close()
    success = ~np.isnan(first_success) & ~fell
    ok = success
    return {"task": task_name, "trials": trials, "success_rate": round(float(success.mean()), 4),
            "exec_time_s": round(float(np.nanmean(first_success[ok])), 3) if ok.any() else None,
            "error_mm": round(float(np.mean(final_err[ok]) * 1000), 1) if ok.any() else None,
            "fall_rate": round(float(fell.mean()), 4),
            "max_penetration_m": round(float(max_pen.max()), 4),
            **motion_figures(task_name, recorder),
            **({"sequences": recorder.sequences()} if keep_sequences else {}),
            "breakdown": _breakdown(task, obj_index, start_xy if task_name == "sit" and not front_start else None,
                                    final_root - start_target, success, fell, first_success,
                                    (max_pen, max_pen_at))}


def _rates(mask: np.ndarray, success: np.ndarray, fell: np.ndarray, first_success: np.ndarray,
           final_offset: np.ndarray) -> dict:
    ok = mask & success
    return {"trials": int(mask.sum()), "success_rate": round(float(success[mask].mean()), 4),
            "exec_time_s": round(float(first_success[ok].mean()), 3) if ok.any() else None,
            "error_mm": round(float(np.linalg.norm(final_offset[ok], axis=1).mean()) * 1000, 1) if ok.any() else None,
            "fall_rate": round(float(fell[mask].mean()), 4)}


def _posed_seat(task, k: int):
    obj = task.objects[k]
    return obj.seat.posed(obj.position, np.degrees(obj.yaw))


def start_sides(task, obj_index: np.ndarray, start_xy: np.ndarray) -> np.ndarray:
    """Where each standing start is, seen from its seat: "front" within 45 degrees
    of the seat's facing, "behind" within 45 degrees of its back, else "side"."""
    seats = [_posed_seat(task, k) for k in obj_index]
    rel = start_xy - np.array([s.center[:2] for s in seats])
    cos = np.sum(rel * np.array([s.facing for s in seats]), 1) / np.maximum(np.linalg.norm(rel, axis=1), 1e-9)
    return np.where(cos > np.cos(np.pi / 4), "front", np.where(cos < -np.cos(np.pi / 4), "behind", "side"))


def _place_kind(obj) -> str:
    """How a trial's place stands to what the shipped policies were trained on, the
    whole seat (centred on the object's origin, facing its +x): "centre" (it is
    that), "off_centre" (beside it, facing the same way: a sofa's other cushions)
    or "turned" (facing another way: a corner sofa's second run)."""
    place, whole = obj.seat, obj.furniture.seat
    if abs((place.facing_yaw_deg - whole.facing_yaw_deg + 180.0) % 360.0 - 180.0) > 45.0:
        return "turned"
    return "centre" if math.dist(place.center[:2], whole.center[:2]) <= 0.05 else "off_centre"


def _breakdown(task, obj_index, start_xy, final_offset, success, fell, first_success, penetration) -> dict:
    """Where the trials fail: by object kind, by where the character started seen
    from the seat (`start_xy`, when given: within 45 degrees of its facing, front;
    of its back, behind; else side), the successful trials' final root offset
    from the target split along the seat's facing (+: ahead), across it (absolute)
    and up (+: above), where the objects are places (seat_places, families) by
    how the place stands to its whole seat (`_place_kind`), and the trials whose
    deepest contact with the object (`penetration`: depth and when) passed 3 cm."""
    max_pen, max_pen_at = penetration
    kinds = np.array([task.objects[k].furniture.kind for k in obj_index])
    facing = np.array([_posed_seat(task, k).facing for k in obj_index])
    out = {"by_kind": {k: dict(_rates(kinds == k, success, fell, first_success, final_offset),
                               max_penetration_m=round(float(max_pen[kinds == k].max()), 4))
                       for k in sorted(set(kinds))}}
    if any(task.objects[k].place is not None for k in obj_index):
        where = np.array([_place_kind(task.objects[k]) for k in obj_index])
        out["by_place"] = {w: _rates(where == w, success, fell, first_success, final_offset)
                           for w in ("centre", "off_centre", "turned") if (where == w).any()}
    if start_xy is not None:
        where = start_sides(task, obj_index, start_xy)
        out["by_start"] = {w: _rates(where == w, success, fell, first_success, final_offset)
                           for w in ("front", "side", "behind") if (where == w).any()}
    if success.any():
        err = final_offset[success]
        across = np.stack([-facing[:, 1], facing[:, 0]], 1)[success]
        out["error_parts_mm"] = {
            "along_facing": round(float(np.mean(np.sum(err[:, :2] * facing[success], 1))) * 1000, 1),
            "across_abs": round(float(np.mean(np.abs(np.sum(err[:, :2] * across, 1)))) * 1000, 1),
            "up": round(float(np.mean(err[:, 2])) * 1000, 1)}
    deep = np.flatnonzero(max_pen > 0.03)
    out["over_3cm_penetration"] = [
        {"trial": int(i), "kind": str(kinds[i]), "start": str(where[i]) if start_xy is not None else None,
         "success": bool(success[i]), "fell": bool(fell[i]), "penetration_m": round(float(max_pen[i]), 4),
         "at_s": round(float(max_pen_at[i]), 2), "time_to_success_s": None if np.isnan(first_success[i])
         else round(float(first_success[i]), 2)}
        for i in deep[np.argsort(-max_pen[deep])]]
    return out


def eval_cli(task: str, trials: int = 1024, seed: int = 11, as_json: bool = False,
             model: str | None = None, start_distance: tuple[float, float] | None = None,
             front_start: bool = False, seated_db: str | None = None, handover_db: str | None = None,
             seat_places: bool = False, family: str | None = None, target_offset: float | None = None) -> int:
    """`start_distance` (sit only): other standing distances than the issue's 1-5 m;
    `target_offset` (sit only): the root target this far above the seat top (a policy
    trained on another offset than the service's, SitTask.target_offset);
    `seat_places` (sit, get-up): every place of a sofa a trial object of its own;
    `family` (sit, get-up): one family's held-out objects only (`family_objects`);
    `front_start` (sit only): just in front of the seat, where the service starts
    the sit policy after walking there; `handover_db` (follow only): from where the
    get-up hands over, walking away. All diagnostics beside the issues' figures."""
    if family is not None and task == "follow":
        raise SystemExit("eval follow: --family is for sit and getup")
    try:
        family_objects(family)  # an unknown family fails before the policy loads
    except ValueError as exc:
        raise SystemExit(f"eval {task}: --family: {exc}") from None
    path = _model_path(task, model)
    policy = open_policy(task, path, threads=2)
    t0 = time.time()
    if task == "follow":
        if handover_db:  # 8 s: the stand and the walk away (at most 1.5 s + 3.5 m from rest)
            result = eval_follow(policy, trials, seed, seconds=HANDOVER_EVAL_S, handover_db=handover_db)
            result["handover_db"] = str(handover_db)
        else:
            result = eval_follow(policy, trials, seed)
    else:
        result = eval_interaction(policy, task, trials, seed,
                                  start_distance=tuple(start_distance or (1.0, 5.0)),
                                  front_start=front_start and task == "sit",
                                  seated_db=seated_db if task == "getup" else None, seat_places=seat_places,
                                  family=family, target_offset=target_offset)
        if seat_places:
            result["seat_places"] = True
        if family is not None:
            result["family"] = family
        if start_distance:
            result["start_distance_m"] = list(start_distance)
        if target_offset is not None and task == "sit":
            result["target_offset_m"] = float(target_offset)
        if front_start and task == "sit":
            result["start"] = "front"
        if seated_db and task == "getup":
            result["seated_db"] = str(seated_db)
    result["wall_s"] = round(time.time() - t0, 1)
    # where the trials fail, on a line of its own: the last line keeps the flat fields
    breakdown = result.pop("breakdown", None)
    if not as_json:
        for k, v in result.items():
            print(f"{k:>14}: {v}")
    if breakdown:
        print(f"breakdown {json.dumps(breakdown)}")
    print(json.dumps(result))
    return 0
