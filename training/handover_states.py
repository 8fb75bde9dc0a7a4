"""Where the get-up policy leaves the character: the follow policy's starts after a get-up.

    python -m training.handover_states [--trials 2048] [--seed 0] [--model models/getup.onnx]
                                       [--seated-db training/runs/getup/seated_poses.npz]
                                       [--out training/runs/follow/handover_states.npz]
                                       [--split test]  (with --seated-db .../seated_poses_test.npz)

In the service a get-up hands the character to the follow policy (a stand, then the
walk away) once the root has held within 20 cm of its target for the scheduler's
GETUP_SETTLE_S. The follow policy's training starts were reference frames of the
walking and idle clips only, and the walk away after a get-up is where the chains
fail most (README, "Chains through the service"). This runs the shipped get-up policy
from the sit policy's seated states on the training objects (never the test ones the
chains are scored on) and keeps each trial's state at that hand-over, so
FollowTask(handover_db=...) can start a share of its episodes there. With `--split
test` and the test objects' seated states it makes the held-out starts of
`interscene eval follow --handover-db`.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from simulation import humanoid as H

DEFAULT_OUT = Path(__file__).parent / "runs" / "follow" / "handover_states.npz"
DEFAULT_SEATED_DB = Path(__file__).parent / "runs" / "getup" / "seated_poses.npz"
TEST_OUT = Path(__file__).parent / "runs" / "follow" / "handover_states_test.npz"


def collect_handover_states(policy, seated_db: Path, trials: int, seed: int,
                            split: str = "train") -> dict[str, np.ndarray]:
    """qpos, qvel (character only) and the object kind of each get-up trial that
    reached the hand-over without a fall; the trials are batched in one env."""
    from training.env import BatchedEnv
    from training.motion_lib import MotionLibrary
    from training.tasks.sit import SUCCESS_RADIUS, GetUpTask, split_objects_per_kind
    from worker import scheduler

    # The seated databases are keyed by object index: the split's own object count.
    task = GetUpTask(split=split, objects_per_kind=split_objects_per_kind(split), iet_steps=None,
                     episode_s=scheduler.GETUP_TIMEOUT_S, seated_db=str(seated_db), seated_db_share=1.0)
    rng = np.random.default_rng(seed)
    env = BatchedEnv(task, MotionLibrary.from_dir(tags=("idle",)), trials)
    state = env.initial_state(rng)
    obs = env.observe(state)
    hand_over = int(round(scheduler.GETUP_SETTLE_S / H.CONTROL_DT))
    kinds = np.array([task.objects[k].furniture.kind for k in state.task["obj_index"]])
    held = np.zeros(trials, dtype=np.int64)
    active = np.ones(trials, dtype=bool)
    kept_q = np.full((trials, H.QPOS_SIZE), np.nan)
    kept_v = np.full((trials, H.QVEL_SIZE), np.nan)
    for _ in range(int(round(scheduler.GETUP_TIMEOUT_S / H.CONTROL_DT))):
        state, out = env.step(rng, state, policy(obs))
        obs = out.obs
        ended = out.terminated | out.truncated
        live = active & ~ended  # an ended trial's state was reset: don't read it
        err = np.linalg.norm(state.task["target"] - state.qpos[:, 0:3], axis=1)
        held = np.where(live & (err < SUCCESS_RADIUS), held + 1, 0)
        done = live & (held >= hand_over)
        kept_q[done], kept_v[done] = state.qpos[done], state.qvel[done]
        active &= ~ended & ~done
        if not active.any():
            break
    env.close()
    ok = ~np.isnan(kept_q[:, 0])
    return {"qpos": kept_q[ok], "qvel": kept_v[ok], "kind": kinds[ok]}


def main(argv: list[str] | None = None) -> int:
    from worker.policy import open_policy
    from training.evaluate import _model_path

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--trials", type=int, default=2048)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--model", default=None, help="get-up ONNX (default: the shipped one)")
    p.add_argument("--seated-db", default=str(DEFAULT_SEATED_DB))
    p.add_argument("--split", choices=["train", "test"], default="train")
    p.add_argument("--out", default=None, help=f"default: {DEFAULT_OUT.name}, or {TEST_OUT.name} for the test split")
    a = p.parse_args(argv)
    states = collect_handover_states(open_policy("getup", _model_path("getup", a.model), threads=2), Path(a.seated_db), a.trials,
                                     a.seed, a.split)
    out = Path(a.out) if a.out else (TEST_OUT if a.split == "test" else DEFAULT_OUT)
    out.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(out, **states)
    by_kind = {str(k): int((states["kind"] == k).sum()) for k in sorted(set(states["kind"]))}
    print(f"{len(states['qpos'])} hand-over states of {a.trials} get-up trials ({by_kind}) -> {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
