"""One synthesis job: scene + instruction in, a simulated motion clip out.

`run_job(scene, instruction, options, progress, should_cancel) -> JobResult` is what
the worker loop calls (services.schemas.RunJob); `synthesize_cli(...)` is the
embedded `interscene synthesize` mode, the same pipeline in-process without Redis.

Stages: cross-field checks (InputError with loc) -> the scene's MuJoCo model
(simulation.scene_model, cached) -> expansion of the actions into steps with every walk
planned (planner errors become InputError at the action) -> the policies the steps
need (a missing one is an InputError at the first action needing it) -> the control
loop: per control step the scheduler's policy reads concat(character_state, goal)
from simulation.observations, its action becomes PD targets held for SUBSTEPS
mj_steps, exactly as in training.

The loop is the hot path. Body states come from MuJoCo's own kinematics
(mj_kinematics + mj_comPos + mj_comVel after the step, `O.MujocoBodyStates`) rather
than from the numpy forward-kinematics pass in simulation.observations.body_states,
which costs several times the physics itself; the two are the same quantities (the
test suite checks them against each other to 1e-9 and every job checks its first
state), and everything downstream of the body states is the shared module's code.
`exact_observations=True` (or INTERSCENE_EXACT_OBS=1) uses body_states instead.

The metrics (metrics.json in embedded mode) and the clip's meta carry `meshes`: per
mesh object the seat found in the world and its collision hull count (`mesh_reports`).

Ends: all steps done (succeeded); a fall, a step timeout, NaN/Inf in the physics,
the simulated-time limit or the wall-clock limit (failed, with the partial clip and
the reason in JobResult.error); should_cancel() -> JobCanceled.
"""
from __future__ import annotations

import json
import math
import os
import sys
import threading
import time
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Sequence

import numpy as np

from simulation import humanoid as H
from simulation import observations as O
from simulation.clip import OTHER_FLOOR, OTHER_SELF, OTHER_WORLD, Clip, ClipRecorder
from services.config import get_settings
from simulation.motion_quality import motion_quality
from services.errors import InputError, JobCanceled
from simulation.scene_model import SceneModel, build_scene_model, point_polygon_distance
from simulation.scene_model import cache_info as scene_cache_info
from services.schemas import Instruction, JobOptions, JobResult, Scene, validate_job
from worker.policy import PolicyError, PolicySet
from worker.scheduler import (JobState, JobVariety, Scheduler, ScenePathPlanner, describe_action, expand_actions,
                              required_policies)

PROGRESS_INTERVAL_S = 0.25  # at most four progress calls a second
CHECK_EVERY = 8  # control steps between wall-clock looks
START_CLEARANCE = 0.1  # the start must be this far outside every object footprint
INIT_NOISE_RAD = 0.005  # seeded perturbation of the initial joint angles
_WARNING_HANDLER_SET = False


def _route_mujoco_warnings() -> None:
    """MuJoCo's default warning handler prints and appends to MUJOCO_LOG.TXT in the
    working directory; a worker reports divergence in the job instead, so send the
    text to logging (process-wide, once)."""
    global _WARNING_HANDLER_SET
    if _WARNING_HANDLER_SET:
        return
    import logging

    import mujoco

    log = logging.getLogger("interscene.mujoco")
    mujoco.set_mju_user_warning(lambda msg: log.warning("MuJoCo: %s", str(msg).strip()))
    _WARNING_HANDLER_SET = True


def _bad_warning_ids() -> tuple[int, ...]:
    import mujoco

    W = mujoco.mjtWarning
    return (int(W.mjWARN_BADQPOS), int(W.mjWARN_BADQVEL), int(W.mjWARN_BADQACC), int(W.mjWARN_BADCTRL))


# ---------------------------------------------------------------------------
# Body states and contacts from MuJoCo
# ---------------------------------------------------------------------------


class ContactProbe:
    """Contacts of each frame, recorded raw (frame, geom1, geom2, dist) in the loop
    and turned into (frame, body, other) rows, per-frame penetration depths into
    objects and their objects once at the end. In the loop, `read()` also says
    whether the pelvis, torso or head touches the floor (a fall)."""

    def __init__(self, sm: SceneModel, capacity: int = 4096):
        m = sm.model
        ng = m.ngeom
        body = np.asarray(m.geom_bodyid)
        self.ngeom = ng
        self.hbody = np.where(body > 0, body - 1, -1).astype(np.int64)  # character body index per geom
        other = np.full(ng, OTHER_WORLD, dtype=np.int64)
        other[sm.geom_object >= 0] = sm.geom_object[sm.geom_object >= 0]
        other[sm.floor_geom] = OTHER_FLOOR
        other[body > 0] = OTHER_SELF
        self.other = other
        fall_body = np.zeros(ng, dtype=bool)
        for name in H.FALL_CONTACT_BODIES:
            fall_body |= body == H.BODY_NAMES.index(name) + 1
        floor = np.zeros(ng, dtype=bool)
        floor[sm.floor_geom] = True
        self.fall_pair = ((fall_body[:, None] & floor[None, :]) | (floor[:, None] & fall_body[None, :])).ravel()
        self.pair_key = np.array([ng, 1], dtype=np.int64)  # (geom1, geom2) @ pair_key: the pair's index in fall_pair
        self._frame = np.zeros(capacity, dtype=np.int32)
        self._geom = np.zeros((capacity, 2), dtype=np.int32)
        self._dist = np.zeros(capacity)
        self.n = 0

    def read(self, data, frame: int) -> bool:
        """Record the contacts of `frame`; True when one of them is a fall contact."""
        k = data.ncon
        if k == 0:
            return False
        c = data.contact
        i = self.n
        if i + k > len(self._dist):
            self._grow(i + k)
        self._frame[i:i + k] = frame
        geom = self._geom[i:i + k]
        geom[:] = c.geom
        self._dist[i:i + k] = c.dist
        self.n = i + k
        return bool(self.fall_pair[geom @ self.pair_key].any())

    def _grow(self, need: int) -> None:
        cap = max(need, 2 * len(self._dist))
        self._frame = np.concatenate([self._frame, np.zeros(cap - len(self._frame), np.int32)])
        self._geom = np.concatenate([self._geom, np.zeros((cap - len(self._geom), 2), np.int32)])
        self._dist = np.concatenate([self._dist, np.zeros(cap - len(self._dist))])

    def truncate(self, frames: int) -> None:
        """Forget contacts of frames >= `frames` (a frame that was not recorded)."""
        keep = int(np.searchsorted(self._frame[:self.n], frames, side="left"))
        self.n = keep

    def finish(self, num_frames: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(rows (C, 3) int32 of (frame, body, other), unique per frame;
        depth (F,) of the deepest penetration into an object per frame;
        object (F,) index of that object, -1 where none)."""
        n = self.n
        f, g, dist = self._frame[:n].astype(np.int64), self._geom[:n].astype(np.int64), self._dist[:n]
        b1, b2 = self.hbody[g[:, 0]], self.hbody[g[:, 1]]
        o1, o2 = self.other[g[:, 0]], self.other[g[:, 1]]
        frame = np.concatenate([f, f])
        body = np.concatenate([b1, b2])
        what = np.concatenate([o2, o1])
        keep = body >= 0
        key = np.unique((frame[keep] * 64 + body[keep]) * 1024 + (what[keep] + 8))
        rows = np.stack([key // (64 * 1024), (key // 1024) % 64, key % 1024 - 8], axis=1).astype(np.int32)
        depth = np.zeros(num_frames)
        obj = np.full(num_frames, -1, dtype=np.int64)
        pen_obj = np.maximum(o1, o2)
        pen = (pen_obj >= 0) & ((b1 >= 0) | (b2 >= 0)) & (dist < 0) & (f < num_frames)
        if pen.any():
            fi, di, oi = f[pen], -dist[pen], pen_obj[pen]
            order = np.lexsort((di, fi))  # by frame, deepest last
            fi, di, oi = fi[order], di[order], oi[order]
            last = np.r_[fi[1:] != fi[:-1], True]
            depth[fi[last]] = di[last]
            obj[fi[last]] = oi[last]
        return rows, depth, obj


# ---------------------------------------------------------------------------
# Validation
# ---------------------------------------------------------------------------


def _input_error_from(errors) -> InputError:
    first = errors[0]
    exc = InputError(list(first.loc), first.msg)
    exc.errors = [e.as_dict() for e in errors]  # type: ignore[attr-defined]
    return exc


def validate_geometry(scene: Scene, sm: SceneModel) -> None:
    """Checks that need the built geometry: the character must start clear of every
    object's real footprint."""
    start = np.asarray(scene.character.position, float)[None]
    for oi in sm.objects.values():
        d = float(point_polygon_distance(start, oi.footprint)[0])
        if d < START_CLEARANCE:
            where = "inside" if d < 0 else f"{d:.2f} m from"
            raise InputError(["scene", "character", "position"],
                             f"the character starts {where} object {oi.id!r} (objects[{oi.index}]); "
                             f"keep at least {START_CLEARANCE:g} m clear of its footprint")


def mesh_reports(scene: Scene, sm: SceneModel) -> list[dict]:
    """What was detected on each mesh object of the built scene: its seat in the world
    (or why it has none) and its collision hull count (one geom per hull)."""
    infos = [o for o in sm.objects.values() if o.kind == "mesh"]
    if not infos:
        return []
    from simulation.meshes import mesh_object_report

    return [mesh_object_report(o.id, o.index, seat=o.seat.seat if o.seat is not None else None,
                               given=scene.objects[o.index].seat is not None,
                               seat_error=o.seat_error.msg if o.seat_error is not None else None,
                               hulls=len(o.geom_ids))
            for o in infos]


# ---------------------------------------------------------------------------
# The job
# ---------------------------------------------------------------------------


@dataclass
class Prepared:
    scene_model: SceneModel
    steps: list
    planner: Any
    policies: PolicySet
    timings: dict
    scene_built: bool = False  # the scene model was built for this job (not taken from the cache)


def prepare(scene: Scene, instruction: Instruction, *, policies: PolicySet | None = None, planner: Any = None,
            models_dir: str | Path | None = None, options: JobOptions | None = None) -> Prepared:
    """Everything before the simulation; raises InputError for bad input. Without a
    `planner`, the scene's shared one with the choices the seed of `options` makes
    (worker.scheduler.JobVariety)."""
    t0 = time.perf_counter()
    errors = validate_job(scene, instruction)
    if errors:
        raise _input_error_from(errors)
    misses = scene_cache_info()["misses"]
    sm = build_scene_model(scene)
    built = scene_cache_info()["misses"] != misses
    start_key = ("start_clear", tuple(scene.character.position))
    if not sm.extra.get(start_key):  # once per scene model and start (the jobs of a batch share both)
        validate_geometry(scene, sm)
        sm.extra[start_key] = True
    t1 = time.perf_counter()
    if planner is None:
        planner = scene_planner(scene, sm).for_job(JobVariety.from_options(options or JobOptions()))
    start = scene.character.position
    steps = expand_actions(instruction.actions, sm, planner, start)
    t2 = time.perf_counter()
    if policies is None:
        policies = PolicySet.load(models_dir if models_dir is not None else os.environ.get(
            "INTERSCENE_MODELS_DIR", "models"))
    for name, j in required_policies(steps).items():
        if name not in policies:
            act = instruction.actions[j]
            raise InputError(["instruction", "actions", j],
                             f"no {name} policy in {policies.manifest_label} (needed for "
                             f"{describe_action(act)!r}); this server cannot do that yet")
    t3 = time.perf_counter()
    # scene_s: checks + the scene model (a cache hit, or the build with mesh
    # decomposition, which is scene_build_s); planning_s includes the planner's grid.
    timings = {"scene_s": t1 - t0, "scene_build_s": sm.build_seconds if built else 0.0,
               "planning_s": t2 - t1, "policies_s": t3 - t2}
    return Prepared(sm, steps, planner, policies, timings, built)


_PLANNERS: "OrderedDict[str, ScenePathPlanner]" = OrderedDict()
_PLANNERS_LOCK = threading.Lock()
PLANNER_CACHE_SIZE = 8


def scene_planner(scene: Scene, sm: SceneModel) -> ScenePathPlanner:
    """One planner (its occupancy grid) per scene content and bounds, shared by the
    jobs of a batch; a start outside an automatic grid grows it when planned from."""
    key = sm.content_hash + "|" + json.dumps(scene.bounds.model_dump() if scene.bounds is not None else None)
    with _PLANNERS_LOCK:
        p = _PLANNERS.get(key)
        if p is not None:
            _PLANNERS.move_to_end(key)
            return p
    p = ScenePathPlanner(scene)
    with _PLANNERS_LOCK:
        _PLANNERS[key] = p
        while len(_PLANNERS) > PLANNER_CACHE_SIZE:
            _PLANNERS.popitem(last=False)
    return p


def _expected_seconds(step) -> float:
    if step.kind in ("walk", "follow"):
        return step.leg.duration + 1.0
    if step.kind == "idle":
        return step.seconds
    return 3.0


def run_job(scene: Scene, instruction: Instruction, options: JobOptions | None,
            progress: Callable[[float], None] | None = None, should_cancel: Callable[[], bool] | None = None, *,
            policies: PolicySet | None = None, planner: Any = None, models_dir: str | Path | None = None,
            hooks: dict | None = None, exact_observations: bool | None = None,
            wall_clock_s: float | None = None) -> JobResult:
    """Synthesize a clip (see the module docstring). `hooks` (tests, debugging):
    {"before_step": fn(k, data)} runs before each control step's physics."""
    t_wall0 = time.perf_counter()
    cpu0 = time.process_time()
    options = options if options is not None else JobOptions()
    settings = get_settings()
    progress = progress or (lambda f: None)
    should_cancel = should_cancel or (lambda: False)
    prep = prepare(scene, instruction, policies=policies, planner=planner, models_dir=models_dir, options=options)
    sim = Simulation(prep, scene, instruction, options, exact_observations=exact_observations)
    limit_s = float(options.max_seconds) if options.max_seconds is not None else float(settings.max_sim_seconds)
    wall = float(wall_clock_s) if wall_clock_s is not None else float(settings.job_wall_clock_s)
    clip = sim.run(limit_s, wall, progress, should_cancel, hooks or {}, t_wall0)
    # wall-clock figures go to the job's metrics only: a seed's clip is the same bytes on every run
    metrics = dict(clip.metrics)
    metrics["realtime_factor"] = sim.realtime_factor
    metrics["wall_s"] = round(time.perf_counter() - t_wall0, 4)
    metrics["cpu_s"] = round(time.process_time() - cpu0, 4)
    metrics["timings"] = {k: round(v, 4) for k, v in {**prep.timings, **sim.timings}.items()}
    metrics["scene_cache"] = "miss" if prep.scene_built else "hit"
    files = result_files(clip, scene, options.formats)
    progress(1.0)
    return JobResult(files=files, metrics=_json_safe(metrics), error=metrics.get("failure"))


def result_files(clip: Clip, scene: Scene, formats: Sequence[str]) -> dict[str, bytes]:
    """The job's files: the clip as npz and/or JSON, and the exports asked for at
    submit (bvh, glb, mp4), made here in the worker with the scene's furniture, so
    the API serves them as stored files. Exports without a clip format keep the clip
    as npz too: other formats can still be made from it later."""
    from services.exports import CLIP_FORMATS

    files: dict[str, bytes] = {}
    for fmt in [f for f in formats if f in CLIP_FORMATS] or ["npz"]:
        files[fmt] = clip.to_npz_bytes() if fmt == "npz" else clip.to_json_bytes()
    exports = [f for f in formats if f not in CLIP_FORMATS]
    if exports:
        from services.exports import export_bytes, load_clip

        stored = load_clip(files.get("npz") or files["json"])  # the clip as a reader of the file sees it
        for fmt in exports:
            files[fmt] = export_bytes(stored, scene, fmt)
    return files


class Simulation:
    """The control loop of one job."""

    def __init__(self, prep: Prepared, scene: Scene, instruction: Instruction, options: JobOptions, *,
                 exact_observations: bool | None = None):
        import mujoco

        self.mj = mujoco
        _route_mujoco_warnings()
        self.prep = prep
        self.sm = prep.scene_model
        self.scene = scene
        self.instruction = instruction
        self.options = options
        self.model = self.sm.model
        self.data = mujoco.MjData(self.model)
        if exact_observations is None:
            exact_observations = os.environ.get("INTERSCENE_EXACT_OBS", "") not in ("", "0")
        self.exact = bool(exact_observations)
        self.reader = (O.NumpyBodyStates if self.exact else O.MujocoBodyStates)(self.model, self.data)
        self.probe = ContactProbe(self.sm)
        self.sched = Scheduler(prep.steps, self.sm, prep.planner)
        self.timings: dict[str, float] = {}
        self.physics_steps = 0

    def initial_state(self) -> None:
        ch = self.scene.character
        d = self.data
        d.qpos[:] = self.model.qpos0
        d.qpos[:H.QPOS_SIZE] = H.standing_qpos(ch.position[0], ch.position[1], math.radians(ch.yaw_deg))
        rng = np.random.default_rng(self.options.seed)
        q = d.qpos[7:H.QPOS_SIZE] + rng.normal(0.0, INIT_NOISE_RAD, H.NUM_DOF)
        d.qpos[7:H.QPOS_SIZE] = np.clip(q, H.JOINT_LOWER, H.JOINT_UPPER)
        d.qvel[:] = 0.0
        d.ctrl[:] = d.qpos[7:H.QPOS_SIZE]
        self.mj.mj_forward(self.model, d)

    def run(self, limit_s: float, wall_s: float, progress, should_cancel, hooks: dict, t_wall0: float) -> Clip:
        from simulation.control import control_step

        mj, m, d = self.mj, self.model, self.data
        sched, reader, probe = self.sched, self.reader, self.probe
        before_step = hooks.get("before_step")
        policies = {name: self.prep.policies.get(name) for name in {s.policy for s in sched.steps}}
        runners = {name: p.one_row_runner() for name, p in policies.items()}
        cs_dim = O.CHARACTER_STATE_DIM
        character_state, heading_inverse, copyto = O.character_state, O.heading_inverse, np.copyto
        max_k = int(math.floor(limit_s / H.CONTROL_DT + 1e-9))
        expected = sum(_expected_seconds(s) for s in sched.steps) or 1.0
        est_frames = int(min(max_k, sum(s.timeout_s + 2.0 for s in sched.steps) / H.CONTROL_DT)) + 2
        rec = ClipRecorder(est_frames, list(self.sm.object_ids))
        warnings = [d.warning[i] for i in _bad_warning_ids()]  # live views of MuJoCo's counters
        w0, w1, w2, w3 = warnings
        n_bad0 = sum(w.number for w in warnings)
        substeps = H.SUBSTEPS
        rows = slice(1, 1 + H.NUM_BODIES)
        qpos_v, qvel_v, ctrl_v = d.qpos[:H.QPOS_SIZE], d.qvel, d.ctrl
        xpos_v, xquat_v = d.xpos[rows], d.xquat[rows]
        isfinite = math.isfinite
        dt = H.CONTROL_DT
        running = JobState.RUNNING

        t_setup = time.perf_counter()
        self.initial_state()
        bs = reader.read()
        if not self.exact:
            O.check_body_states(bs, d.qpos, d.qvel)
        probe.read(d, 0)
        sched.begin(0, bs)
        rec.record(0.0, sched.action_index, sched.step_index, qpos_v, xpos_v, xquat_v)
        stop_reason: str | None = None
        diverged = False
        last_progress = time.perf_counter()
        frac_done = 0.0
        k = 0
        index = -2
        state_in = goal_in = run_fn = action_out = None
        t_loop = time.perf_counter()
        c_loop = time.process_time()
        while sched.state is running:
            if should_cancel():
                raise JobCanceled("canceled")
            if k >= max_k:
                stop_reason = f"reached the simulated-time limit of {limit_s:g} s"
                break
            if sched.index != index:
                index = sched.index
                buf, run_fn, action_out = runners[sched.current.step.policy]
                state_in, goal_in = buf[:, :cs_dim], buf[:, cs_dim:]
            hinv = heading_inverse(bs)  # shared by the state and the goal
            copyto(state_in, character_state(bs, hinv))
            copyto(goal_in, sched.goal(bs, hinv))
            run_fn()
            control_step(m, d, action_out[0], ctrl_v,
                         None if before_step is None else (lambda data, k=k: before_step(k, data)))
            k += 1
            # MuJoCo resets the state (and counts a warning) when it meets NaN/Inf or
            # huge values; a non-finite state after the last substep shows in the sums.
            if (w0.number + w1.number + w2.number + w3.number != n_bad0
                    or not isfinite(qpos_v.sum() + qvel_v.sum())):
                diverged = True
                run = sched.current
                stop_reason = (f"the physics diverged (NaN/Inf or huge values in the state) at t={k * dt:.2f} s "
                               f"during step {run.step.index} ({run.step.label})")
                k -= 1
                break
            bs = reader.read()
            if k == 1 and not self.exact:  # once with velocities too
                O.check_body_states(bs, d.qpos, d.qvel)
            fall_contact = probe.read(d, k)
            sched.update(k, bs, fall_contact)
            rec.record(k * dt, sched.action_index, sched.step_index, qpos_v, xpos_v, xquat_v)
            if k % CHECK_EVERY == 0:
                now = time.perf_counter()
                if now - t_wall0 > wall_s:
                    stop_reason = f"exceeded the wall-clock limit of {wall_s:g} s"
                    break
                if now - last_progress >= PROGRESS_INTERVAL_S:
                    last_progress = now
                    frac_done = max(frac_done, min(0.99, self._fraction(expected)))
                    progress(frac_done)
        t_end = time.perf_counter()
        self.timings["loop_cpu_s"] = time.process_time() - c_loop
        self.physics_steps = k * substeps
        if stop_reason is not None:
            sched.abort(stop_reason, k)
        probe.truncate(rec.n)
        contacts, depth, pen_obj = probe.finish(rec.n)
        for f in np.flatnonzero(depth > 0):
            s = int(rec.step_index[f])
            if 0 <= s < len(sched.runs) and depth[f] > sched.runs[s].max_penetration:
                sched.runs[s].max_penetration = float(depth[f])
                sched.runs[s].penetration_object = self.sm.object_ids[pen_obj[f]]
        self.timings.update({"setup_s": t_loop - t_setup, "loop_s": t_end - t_loop})
        self.realtime_factor = round(k * H.CONTROL_DT / (t_end - t_loop), 2) if t_end > t_loop else None
        return self._clip(rec, k, diverged, contacts)

    def _fraction(self, expected: float) -> float:
        sched = self.sched
        done = sum(_expected_seconds(r.step) for r in sched.runs[:max(sched.index, 0)])
        run = sched.current
        cur = 0.0
        if run is not None and run.k_start >= 0:
            cur = min((sched.k - run.k_start) * H.CONTROL_DT, _expected_seconds(run.step))
        return (done + cur) / expected

    def _clip(self, rec: ClipRecorder, k: int, diverged: bool, contacts: np.ndarray) -> Clip:
        sched = self.sched
        steps = sched.step_metrics()
        actions = sched.action_metrics(self.instruction.actions)
        # Motion quality (simulation.motion_quality), of the whole clip and of each
        # action's own frames; the walking figures count only frames that walk.
        qpos = rec.qpos[:rec.n]
        for a in actions:
            a["motion"] = motion_quality([qpos[rec.action_index[:rec.n] == a["index"]]], H.CONTROL_DT,
                                         walking=a["do"] in ("walk_to", "follow"))
        pen = max((s["max_penetration_m"] for s in steps), default=0.0)
        pen_obj = next((s["penetration_object"] for s in steps if s["max_penetration_m"] == pen and pen > 0), None)
        sim_s = k * H.CONTROL_DT
        ok = sched.state is JobState.SUCCEEDED
        metrics = {
            "status": "succeeded" if ok else "failed",
            "success": ok,
            "failure": None if ok else (sched.failure or "stopped"),
            "duration_s": round(sim_s, 4),
            "frames": rec.n,
            "physics_steps": k * H.SUBSTEPS,
            "fell": any(s["fell"] for s in steps),
            "diverged": diverged,
            "max_penetration_m": round(pen, 5),
            "max_penetration_object": pen_obj,
            "replans": sched.replans,
            "start_replans": sum(r.start_replans for r in sched.runs),
            "variety": self.prep.planner.variety.describe(),
            "motion": motion_quality([qpos], H.CONTROL_DT, walking=True),
            "actions": actions,
            "steps": steps,
            "events": sched.events[-100:],
            "policies": {n: self.prep.policies.get(n).describe() for n in {s.policy for s in sched.steps}},
            "scene_hash": self.sm.content_hash,
            "seed": self.options.seed,
            "observations": "numpy_fk" if self.exact else "mujoco_kinematics",
        }
        meshes = mesh_reports(self.scene, self.sm)
        if meshes:
            metrics["meshes"] = meshes
        meta = {"scene_hash": self.sm.content_hash, "seed": self.options.seed, "control_dt": H.CONTROL_DT,
                "physics_dt": H.PHYSICS_DT, "substeps": H.SUBSTEPS}
        if meshes:
            meta["meshes"] = meshes
        return rec.finish(contacts=contacts, actions=[{"index": j, "do": a.do, "label": describe_action(a)}
                                   for j, a in enumerate(self.instruction.actions)],
                          steps=[s.step.to_dict() for s in sched.runs], paths=sched.paths, metrics=metrics,
                          meta=meta)


# ---------------------------------------------------------------------------
# Embedded mode
# ---------------------------------------------------------------------------


class _Bar:
    def __init__(self, enabled: bool, stream=None):
        self.enabled = enabled
        self.stream = stream or sys.stderr
        self.last = -1

    def __call__(self, frac: float) -> None:
        if not self.enabled:
            return
        pct = int(round(100 * max(0.0, min(1.0, frac))))
        if pct == self.last:
            return
        self.last = pct
        n = pct * 30 // 100
        self.stream.write(f"\r[{'#' * n}{'-' * (30 - n)}] {pct:3d}%")
        self.stream.flush()

    def close(self) -> None:
        if self.enabled and self.last >= 0:
            self.stream.write("\n")
            self.stream.flush()


def _load_json(path: str, what: str) -> Any:
    try:
        return json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise InputError([what], f"file not found: {path}") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError([what], f"cannot read {path}: {exc}") from None
    except json.JSONDecodeError as exc:
        raise InputError([what], f"{path} is not valid JSON: {exc}") from None


def synthesize_cli(scene_path: str, instruction_path: str, out_dir: str, seed: int = 0,
                   max_seconds: float | None = None, formats: str | Sequence[str] = "npz,json",
                   progress: bool = True, speed: float | None = None, style: str | None = None) -> int:
    """`interscene synthesize SCENE.json INSTRUCTION.json -o OUT [--seed N] [--speed M/S]
    [--style NAME]` (the job options of those names): writes
    clip.npz / clip.json and metrics.json. Exit codes: 0 success, 1 the simulation
    failed (files still written), 2 bad input, 3 a server-side problem (policies)."""
    from pydantic import ValidationError

    from services.exports import ExportError
    from services.schemas import field_errors_from_pydantic

    err = sys.stderr
    fmts = [f.strip() for f in formats.split(",")] if isinstance(formats, str) else list(formats)
    fmts = [f for f in fmts if f]
    try:
        scene_raw = _load_json(scene_path, "scene")
        instr_raw = _load_json(instruction_path, "instruction")
        problems = []
        scene = instruction = options = None
        for what, model, raw in (("scene", Scene, scene_raw), ("instruction", Instruction, instr_raw)):
            try:
                obj = model.model_validate(raw)
            except ValidationError as exc:
                problems += field_errors_from_pydantic(exc, [what])
                continue
            if what == "scene":
                scene = obj
            else:
                instruction = obj
        try:
            given = {k: v for k, v in (("speed", speed), ("style", style)) if v is not None}
            options = JobOptions(seed=seed, max_seconds=max_seconds, formats=fmts, **given)
        except ValidationError as exc:
            problems += field_errors_from_pydantic(exc, ["options"])
        if problems:
            for p in problems:
                print(f"error: {'.'.join(map(str, p.loc))}: {p.msg}", file=err)
            return 2
        bar = _Bar(progress)
        try:
            result = run_job(scene, instruction, options, bar, None)
        finally:
            bar.close()
    except InputError as exc:
        for e in getattr(exc, "errors", None) or [exc.as_dict()]:
            print(f"error: {'.'.join(map(str, e['loc']))}: {e['msg']}", file=err)
        return 2
    except PolicyError as exc:
        print(f"error: {exc}", file=err)
        return 3
    except ExportError as exc:
        print(f"error: export: {exc}", file=err)
        return 3
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    for fmt, data in result.files.items():
        if fmt in fmts:
            (out / f"clip.{fmt}").write_bytes(data)
    m = result.metrics
    (out / "metrics.json").write_text(json.dumps(_json_safe(m), indent=2) + "\n")
    if result.error:
        print(f"reason: {result.error}", file=err)
    print(f"{m.get('status')}: {m.get('duration_s')} s simulated in {m.get('wall_s')} s "
          f"({m.get('frames')} frames, {m.get('replans')} replans); wrote {out}", file=err)
    return 1 if result.error else 0


def _json_safe(x: Any) -> Any:
    from simulation.clip import _finite_or_none

    return _finite_or_none(x)


__all__ = ["run_job", "synthesize_cli", "prepare", "Simulation", "ContactProbe", "validate_geometry", "mesh_reports"]
