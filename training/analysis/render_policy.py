"""Look at a policy: contact sheets of the exported ONNX policy on held-out trials.

    python -m training.analysis.render_policy sit --trials 2 --out training/runs/sit/policy_frames.png

Each row is one trial (the same held-out starts as `interscene eval`), frames evenly
spaced over the episode, the camera following the root (or fixed on the seat for the
interaction tasks, so sliding into place shows). `--reference CLIP` puts a row of
that reference clip (training/motions/clips/CLIP.npz, on a bare floor, the same
window's span) on top, to look at the policy beside the motion it is meant to resemble:

    python -m training.analysis.render_policy follow --trials 2 --window 2 1 --reference walk \
        --out docs/figures/follow_gait.png
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from simulation import humanoid as H
from simulation.render import contact_sheet, render_frames, save_png
from worker.policy import open_policy
from training.evaluate import _model_path, _start_trials, follow_task, interaction_task


def rollout_qpos(task_name: str, policy, trials: int, seed: int, seconds: float,
                 front_start: bool = False, seated_db: str | None = None, handover_db: str | None = None,
                 family: str | None = None):
    """(env, qpos per step (steps, trials, nq), per-trial end step); `front_start`,
    `seated_db`, `handover_db` and `family` as for the eval (training.evaluate)."""
    task = follow_task(seconds, handover_db) if task_name == "follow" else interaction_task(
        task_name, seconds, front_start=front_start, seated_db=seated_db, family=family)
    if task_name != "follow":
        task.assignment_seed += seed
    env, state, obs, rng, steps = _start_trials(task, trials, seed, seconds)
    frames = [state.qpos.copy()]
    end = np.full(trials, steps)
    for k in range(steps):
        state, out = env.step(rng, state, policy(obs))
        obs = out.obs
        ended = (out.terminated | out.truncated) & (end == steps)
        end[ended] = k + 1
        frames.append(state.qpos.copy())
    env.close()
    return env, np.stack(frames), end


def render_policy(task_name: str, out: Path, trials: int = 2, seed: int = 11, seconds: float | None = None,
                  columns: int = 8, model: str | None = None, window: tuple[float, float] | None = None,
                  front_start: bool = False, seated_db: str | None = None, kind: str | None = None,
                  start: str | None = None, handover_db: str | None = None,
                  reference: str | None = None, family: str | None = None) -> Path:
    """`window` (start, span) in seconds: frames from that stretch only (e.g. a
    gait cycle at 15 frames a second) instead of the whole episode. `kind`
    (chair, stool, sofa) and `start` (sit: front, side, behind, as the eval's
    breakdown names them): only trials of that object kind and start side, picked
    from 16 times as many held-out trials. `family`: that family's held-out objects
    only, every place a trial object (as `interscene eval --family`)."""
    seconds = seconds or (12.0 if task_name == "follow" else 6.0)
    policy = open_policy(task_name, _model_path(task_name, model), threads=2)
    picky = task_name != "follow" and (kind or start)
    env, qpos, end = rollout_qpos(task_name, policy, trials * 16 if picky else trials, seed, seconds,
                                  front_start, seated_db, handover_db, family)
    chosen = np.arange(trials)
    if picky:
        from training.evaluate import start_sides

        objects = env.task.env_object
        ok = np.ones(len(objects), dtype=bool)
        if kind:
            ok &= np.array([env.task.objects[k].furniture.kind == kind for k in objects])
        if start:
            ok &= start_sides(env.task, objects, qpos[0, :, :2]) == start
        chosen = np.flatnonzero(ok)[:trials]
        if not len(chosen):
            raise SystemExit(f"no held-out trial of {trials * 16} has kind={kind} start={start}")
    images = [] if reference is None else reference_frames(reference, columns, window)
    for i in chosen:
        last = max(1, int(end[i]) - 1)  # the frame before any reset
        lo, hi = 0, last
        if window is not None:
            lo = min(last, int(round(window[0] / H.CONTROL_DT)))
            hi = min(last, int(round((window[0] + window[1]) / H.CONTROL_DT)))
        picks = np.linspace(lo, hi, columns).round().astype(int)
        mj_model = env.models[i] if env.models else env.model
        lookat, distance = None, 3.0
        if task_name != "follow":
            # Frame the seat and the character together: the seat stays put on screen,
            # so a character sliding into place shows.
            seat = env.task.object_arrays(np.array([env.task.env_object[i]]))[3][0]
            roots = qpos[: last + 1, i, :2]
            reach = float(np.max(np.linalg.norm(roots - seat[:2], axis=1)))
            lookat = np.array([*(seat[:2] + 0.5 * (roots.mean(0) - seat[:2])), 0.6])
            distance = max(3.0, 1.3 * reach + 1.5)
        images += render_frames(mj_model, qpos[picks, i], width=320, height=320, distance=distance,
                                lookat=lookat)
    save_png(contact_sheet(images, columns=columns), out)
    return out


def reference_frames(name: str, columns: int, window: tuple[float, float] | None = None) -> list:
    """One row of frames of reference clip `name`: the first `window[1]` seconds of
    it (the clips are a step cycle or two, so a window's start may lie past their
    end), else the whole clip; the camera follows the root as for the follow rows."""
    from simulation.motion import Motion
    from training.motion_lib import CLIP_DIR

    clip = Motion.load(CLIP_DIR / f"{name}.npz")
    last = clip.num_frames - 1
    hi = last if window is None else min(last, int(round(window[1] * clip.fps)))
    picks = np.linspace(0, hi, columns).round().astype(int)
    return render_frames(H.build_model(), clip.qpos[picks], width=320, height=320, distance=3.0)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("task", choices=["follow", "sit", "getup"])
    p.add_argument("--trials", type=int, default=2)
    p.add_argument("--seed", type=int, default=11)
    p.add_argument("--seconds", type=float, default=None)
    p.add_argument("--model", default=None)
    p.add_argument("--window", type=float, nargs=2, metavar=("START", "SPAN"), default=None,
                   help="frames from this stretch of each trial only (seconds)")
    p.add_argument("--columns", type=int, default=8)
    p.add_argument("--front", action="store_true", help="sit: start just in front of the seat")
    p.add_argument("--seated-db", default=None, help="getup: start from these seated states")
    p.add_argument("--handover-db", default=None,
                   help="follow: start from these get-up hand-over states, stand and walk away")
    p.add_argument("--kind", choices=["chair", "stool", "sofa"], default=None,
                   help="sit/getup: only trials on this kind of object")
    p.add_argument("--family", default=None,
                   help="sit/getup: only this family's held-out objects (as for interscene eval --family)")
    p.add_argument("--start", choices=["front", "side", "behind"], default=None,
                   help="sit: only trials that start on this side of the seat")
    p.add_argument("--reference", default=None, metavar="CLIP",
                   help="a first row of this reference clip (training/motions/clips/CLIP.npz)")
    p.add_argument("--out", required=True)
    a = p.parse_args(argv)
    print(render_policy(a.task, Path(a.out), a.trials, a.seed, a.seconds, columns=a.columns, model=a.model,
                        window=tuple(a.window) if a.window else None, front_start=a.front,
                        seated_db=a.seated_db, kind=a.kind, start=a.start, handover_db=a.handover_db,
                        reference=a.reference, family=a.family))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
