"""Synthesis benchmark: one job's control loop against bare MuJoCo stepping.

Runs a 30 s clip from examples/ (corridor_walk by default: its walk and follow,
then an idle that pads the clip to --seconds; --seconds caps it) in this one process
and reports

- the pipeline: simulated seconds per CPU-second of the control loop (policy
  inference, observations, scheduler, contacts, clip recording and physics),
- bare physics: the same number of mj_steps in the same model from the same
  initial state with the same controls (recorded from the pipeline run and
  replayed; the trajectory is identical), nothing else,

and their ratio. Targets: >= 100x real time per core, <= 1.5x bare physics.

If the character falls (a policy still in training), the clip ends there; with
--keep-going falls do not end the job so the full --seconds are measured (the
character then spends time on the floor, where contacts make the physics itself
dearer: the ratio is then flattering, the x-real-time figure a little pessimistic).

    .venv/bin/python bench/bench_synthesis.py [--example corridor_walk] [--seconds 30]
        [--repeat 3] [--keep-going] [--profile] [--exact] [--check]

--check exits 1 when a target is missed.
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from simulation import humanoid as H  # noqa: E402
from services.schemas import Instruction, JobOptions, Scene  # noqa: E402
from worker import pipeline as PL  # noqa: E402

TARGET_REALTIME = 200.0  # issue 25: real time per core for a 30 s clip
TARGET_RATIO = 1.3  # issue 25: per control step against bare physics


def load_example(name: str, seconds: float) -> tuple[Scene, Instruction]:
    d = REPO / "examples" / name
    scene = Scene.model_validate_json((d / "scene.json").read_text())
    raw = json.loads((d / "instruction.json").read_text())
    raw["actions"].append({"do": "idle", "seconds": min(60.0, seconds)})  # pad; max_seconds cuts the clip
    return scene, Instruction.model_validate(raw)


def make_sim(scene, instr, seconds: float, keep_going: bool, exact: bool = False):
    opts = JobOptions(seed=0, max_seconds=seconds, formats=["npz"])
    prep = PL.prepare(scene, instr)
    sim = PL.Simulation(prep, scene, instr, opts, exact_observations=exact)
    if keep_going:  # benchmark only: neither falls nor step timeouts end the clip
        from worker import scheduler as S

        S.FOLLOW_EXTRA_S = S.SIT_TIMEOUT_S = S.GETUP_TIMEOUT_S = 1e4
        sim.sched._fallen = lambda run, bs, contact: None
    return sim


def run_pipeline(scene, instr, seconds, keep_going, record: bool = False, exact: bool = False):
    sim = make_sim(scene, instr, seconds, keep_going, exact)
    ctrls: list[np.ndarray] = []
    hooks = {"before_step": (lambda k, d: ctrls.append(d.ctrl.copy()))} if record else {}
    clip = sim.run(seconds, 1e9, lambda f: None, lambda: False, hooks, time.perf_counter())
    return sim, clip, (np.array(ctrls) if record else None)


def run_bare(sim, ctrls: np.ndarray) -> tuple[float, np.ndarray]:
    """Bare physics: the same initial state, the recorded controls, mj_step only."""
    import mujoco

    m = sim.model
    d = mujoco.MjData(m)
    sim2 = PL.Simulation.__new__(PL.Simulation)  # reuse initial_state() on a fresh MjData
    sim2.mj, sim2.model, sim2.data, sim2.scene, sim2.options = mujoco, m, d, sim.scene, sim.options
    PL.Simulation.initial_state(sim2)
    n = H.SUBSTEPS
    c0 = time.process_time()
    for u in ctrls:
        d.ctrl[:] = u
        d.qacc_warmstart[:] = 0.0  # as simulation.control.control_step does (the training physics)
        mujoco.mj_step(m, d, n)
    return time.process_time() - c0, d.qpos.copy()


def profile_step(sim_factory, steps: int = 600) -> dict:
    """Mean CPU microseconds per control step of each part of the loop (a separate,
    instrumented run: the parts as the loop runs them)."""
    import mujoco

    from simulation import observations as O

    sim = sim_factory()
    m, d = sim.model, sim.data
    sim.initial_state()
    bs = sim.reader.read()
    sched = sim.sched
    sched.begin(0, bs)
    pols = {n: sim.prep.policies.get(n) for n in {s.policy for s in sched.steps}}
    runners = {n: p.one_row_runner() for n, p in pols.items()}  # as the pipeline runs them
    t = dict.fromkeys(["character_state", "goal", "policy", "ctrl", "physics", "body_states", "contacts",
                       "scheduler", "record"], 0.0)
    rec = PL.ClipRecorder(steps + 1, list(sim.sm.object_ids))
    pc = time.process_time
    k = 0
    for k in range(1, steps + 1):
        if sched.state is not PL.JobState.RUNNING:
            break
        name = sched.current.step.policy
        buf, run, action = runners[name]
        a0 = pc()
        hinv = O.heading_inverse(bs)
        np.copyto(buf[:, :O.CHARACTER_STATE_DIM], O.character_state(bs, hinv))
        a1 = pc()
        np.copyto(buf[:, O.CHARACTER_STATE_DIM:], sched.goal(bs, hinv))
        a2 = pc()
        run()
        a3 = pc()
        H.action_to_target(action[0], out=d.ctrl)
        a4 = pc()
        d.qacc_warmstart[:] = 0.0
        mujoco.mj_step(m, d, H.SUBSTEPS)
        a5 = pc()
        bs = sim.reader.read()
        a6 = pc()
        fall = sim.probe.read(d, k)
        a7 = pc()
        sched.update(k, bs, fall)
        a8 = pc()
        rec.record(k * H.CONTROL_DT, sched.action_index, sched.step_index, d.qpos[:H.QPOS_SIZE], d.xpos[1:16],
                   d.xquat[1:16])
        a9 = pc()
        for key, dt in zip(t, (a1 - a0, a2 - a1, a3 - a2, a4 - a3, a5 - a4, a6 - a5, a7 - a6, a8 - a7, a9 - a8)):
            t[key] += dt
    return {key: 1e6 * v / max(k, 1) for key, v in t.items()}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--example", default="corridor_walk")
    ap.add_argument("--seconds", type=float, default=30.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--keep-going", action="store_true", help="falls do not end the clip")
    ap.add_argument("--profile", action="store_true", help="also print the per-step cost of each part")
    ap.add_argument("--exact", action="store_true",
                    help="also time the loop with simulation.observations.body_states (numpy FK) for the body states")
    ap.add_argument("--check", action="store_true", help="exit 1 when a target is missed")
    args = ap.parse_args(argv)

    scene, instr = load_example(args.example, args.seconds)
    # warm-up: planner JIT, scene model cache, policy sessions
    run_pipeline(scene, instr, min(args.seconds, 2.0), False)
    pipe_cpu, bare_cpu, sims = [], [], []
    clip = None
    for _ in range(max(1, args.repeat)):
        sim, clip, ctrls = run_pipeline(scene, instr, args.seconds, args.keep_going, record=True)
        sim_t, clip_t, _ = run_pipeline(scene, instr, args.seconds, args.keep_going)  # untimed hooks: none
        assert clip_t.num_frames == clip.num_frames
        np.testing.assert_allclose(clip_t.root_pos, clip.root_pos)  # deterministic: the replay is the same motion
        pipe_cpu.append(sim_t.timings["loop_cpu_s"])
        b, q_end = run_bare(sim, ctrls)
        np.testing.assert_allclose(q_end[:3], clip.root_pos[-1], atol=1e-6)
        bare_cpu.append(b)
        sims.append(len(ctrls) * H.CONTROL_DT)
    sim_s = sims[0]
    p, b = statistics.median(pipe_cpu), statistics.median(bare_cpu)
    steps = int(round(sim_s / H.PHYSICS_DT))
    m = clip.metrics
    print(f"example {args.example}: {sim_s:.2f} s simulated ({clip.num_frames} frames, {steps} physics steps), "
          f"status {m['status']}{': ' + m['failure'] if m['failure'] else ''}")
    head = clip.body_pos[:, H.BODY_NAMES.index("head"), 2]
    down = float(np.mean(head < 0.9))
    if args.keep_going:
        print(f"  keep-going: falls and step timeouts do not end the clip; the head is below 0.9 m in "
              f"{100 * down:.0f}% of the frames (the character is down for that share of the physics)")
    elif m["fell"]:
        print("  the character fell: the clip ends there (try --keep-going to measure the full length)")
    print(f"pipeline     : {p:.3f} CPU-s  -> {sim_s / p:7.1f} x real time per core "
          f"(target >= {TARGET_REALTIME:g}x)")
    print(f"bare physics : {b:.3f} CPU-s  -> {sim_s / b:7.1f} x real time per core")
    print(f"ratio        : {p / b:.2f} x bare physics (target <= {TARGET_RATIO:g}x)")
    print(f"per control step: pipeline {1e6 * p / len(ctrls):.0f} us, bare physics {1e6 * b / len(ctrls):.0f} us "
          f"(median of {len(pipe_cpu)} runs)")
    if args.exact:
        sim_x, clip_x, _ = run_pipeline(scene, instr, args.seconds, args.keep_going, exact=True)
        px = sim_x.timings["loop_cpu_s"]
        sx = (clip_x.num_frames - 1) * H.CONTROL_DT
        print(f"numpy-FK body states: {px:.3f} CPU-s for {sx:.2f} s -> {sx / px:7.1f} x real time per core")
    if args.profile:
        prof = profile_step(lambda: make_sim(scene, instr, args.seconds, True))
        print("per control step, microseconds (instrumented run):")
        for k, v in prof.items():
            print(f"  {k:16s} {v:7.1f}")
    ok = sim_s / p >= TARGET_REALTIME and p / b <= TARGET_RATIO
    if args.check and not ok:
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
