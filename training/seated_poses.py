"""Seated pose sampling: the trained sit policy makes the get-up policy's start states.

    python -m training.seated_poses [--per-object 300] [--out training/runs/getup/seated_poses.npz]
                                    [--front-start-share S] [--seat-places] [--fill]

The sit policy (models/sit.onnx) runs on every training object from random 1-5 m
starts (a share S of them just in front of the seat). Once the root has held within
20 cm of the sit target for a while, later states are candidates; one is kept only
if it passes the checks a seated person passes: the pelvis or thighs touch the seat
(no floating), nothing sinks more than 1 cm into the object, the pelvis is over the
seat, and the body is upright (head well above the pelvis, feet below it). The database stores qpos and
qvel per object, and GetUpTask(seated_db=...) starts its episodes from it.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import mujoco
import numpy as np

from simulation import humanoid as H
from training.state_db import load_seated_database, save_seated_database
from training.tasks.sit import SUCCESS_RADIUS, SitTask, TRAIN_OBJECTS_PER_KIND, split_objects_per_kind
from worker.scheduler import SIT_SETTLE_S

# control steps within the target radius before states count as seated: as long
# as the service's sit holds before a get-up starts
SETTLE_STEPS = int(round(SIT_SETTLE_S / H.CONTROL_DT))
MAX_PENETRATION = 0.01
SEAT_CONTACT_BODIES = ("pelvis", "right_thigh", "left_thigh")
KEEP_EVERY = 10  # control steps between the states one trial contributes
# A seated person's head is well above the pelvis and the feet are below it: the
# first sampling (session 5) kept poses lying across a chair with the legs in the
# air, which pass the contact and footprint checks.
MIN_HEAD_ABOVE_PELVIS = 0.35


def seated_checks(model, data, seat, obj_geoms: set[int]) -> bool:
    """Pelvis or thighs on the object, nothing deeper than 1 cm into it, pelvis above
    the seat surface's footprint, upright (head at least MIN_HEAD_ABOVE_PELVIS above
    the pelvis, both feet below it)."""
    contact_bodies = {H.BODY_NAMES.index(b) + 1 for b in SEAT_CONTACT_BODIES}
    touching = False
    for c in data.contact[: data.ncon]:
        g1, g2 = c.geom1, c.geom2
        if g1 in obj_geoms or g2 in obj_geoms:
            if -c.dist > MAX_PENETRATION:
                return False
            other = g2 if g1 in obj_geoms else g1
            touching |= int(model.geom_bodyid[other]) in contact_bodies
    pelvis = data.xpos[1]
    facing = np.array(seat.facing)
    rel = pelvis[:2] - np.asarray(seat.center[:2])
    along, across = rel @ facing, rel @ np.array([-facing[1], facing[0]])
    over_seat = abs(along) <= seat.depth / 2 + 0.05 and abs(across) <= seat.width / 2
    head = data.xpos[H.BODY_NAMES.index("head") + 1]
    feet = data.xpos[H.FOOT_BODY_IDS + 1]
    upright = head[2] - pelvis[2] >= MIN_HEAD_ABOVE_PELVIS and bool((feet[:, 2] < pelvis[2]).all())
    return touching and over_seat and pelvis[2] > seat.height and upright


def sample_seated_poses(policy, per_object: int = 300, envs_per_object: int = 8, seconds: float = 10.0,
                        seed: int = 0, max_rounds: int = 20, front_start_share: float = 0.0,
                        every: int = KEEP_EVERY, split: str = "train",
                        objects_per_kind: int = TRAIN_OBJECTS_PER_KIND, seat_places: bool = False,
                        only: list[int] | None = None) -> dict[int, tuple[np.ndarray, np.ndarray]]:
    """Up to `per_object` seated states per training object, from sit trials 1-5 m
    away (or, a `front_start_share` of them, just in front of the seat, where the
    service's walk hands over); a trial contributes one state every `every` steps
    once settled, so a database is many sit-downs, not a few held poses. `split`
    "test" (10 objects per kind, as `interscene eval getup` uses) makes the
    held-out get-up starts. `only`: just these objects (indices into the split's
    objects, the database's keys), each with `envs_per_object` trials a round.
    `seat_places`: every place of a sofa an object of its own (SitTask.seat_places),
    for a get-up trained with the same option."""
    from training.env import BatchedEnv
    from training.motion_lib import MotionLibrary

    task = SitTask(iet_steps=None, clip_init_prob=0.0, episode_s=seconds, front_start_share=front_start_share,
                   split=split, objects_per_kind=objects_per_kind, seat_places=seat_places)
    index = list(range(len(task.objects))) if only is None else list(only)
    task.objects = [task.objects[i] for i in index]
    n_obj = len(task.objects)
    env = BatchedEnv(task, MotionLibrary.from_dir(tags=("idle", "locomotion")), n_obj * envs_per_object)
    rng = np.random.default_rng(seed)
    obj_geoms = {i for i in range(env.model.ngeom) if env.model.geom(i).name.startswith("obj:")}
    kept: dict[int, list[tuple[np.ndarray, np.ndarray]]] = {i: [] for i in range(n_obj)}
    steps = int(round(seconds / H.CONTROL_DT))
    for _r in range(max_rounds):
        state = env.initial_state(rng)
        obs = env.observe(state)
        near = np.zeros(env.num_envs, dtype=np.int64)
        for _k in range(steps):
            state, out = env.step(rng, state, policy(obs))
            obs = out.obs
            _, _, _, target = task.object_arrays(state.task["obj_index"])
            err = np.linalg.norm(target - state.qpos[:, :3], axis=1)
            near = np.where(err < SUCCESS_RADIUS, near + 1, 0)
            near[out.terminated | out.truncated] = 0
            for i in np.flatnonzero((near > SETTLE_STEPS) & ((near - SETTLE_STEPS) % every == 1)):
                o = int(state.task["obj_index"][i])
                if len(kept[o]) >= per_object:
                    continue
                model, data = env.models[i], env.scratch_data(i)
                data.qpos[:] = state.qpos[i]
                data.qvel[:] = state.qvel[i]
                mujoco.mj_forward(model, data)
                if seated_checks(model, data, task.objects[o].seat, obj_geoms):
                    kept[o].append((state.qpos[i].copy(), state.qvel[i].copy()))
        counts = [len(v) for v in kept.values()]
        print(f"round {_r + 1}: {sum(counts)} seated states, {sum(c >= per_object for c in counts)} of "
              f"{n_obj} objects full, fewest {min(counts)}", flush=True)
        if all(c >= per_object for c in counts):
            break
    env.close()
    return {index[o]: (np.array([q for q, _ in v]), np.array([v_ for _, v_ in v])) for o, v in kept.items() if v}


def fill_database(db: dict[int, tuple[np.ndarray, np.ndarray]], policy, per_object: int,
                  num_objects: int, envs: int = 64, **kwargs) -> dict[int, tuple[np.ndarray, np.ndarray]]:
    """`db` topped up to `per_object` states on each of its `num_objects` objects: the
    ones short of it get trials of their own (`envs` between them each round)."""
    have = {o: len(db[o][0]) if o in db else 0 for o in range(num_objects)}
    short = [o for o, n in have.items() if n < per_object]
    if not short:
        return db
    need = max(per_object - have[o] for o in short)
    extra = sample_seated_poses(policy, per_object=need, envs_per_object=max(8, envs // len(short)),
                                only=short, **kwargs)
    out = dict(db)
    for o, (q, v) in extra.items():
        if o in out:
            keep = per_object - len(out[o][0])
            q, v = np.concatenate([out[o][0], q[:keep]]), np.concatenate([out[o][1], v[:keep]])
        out[o] = (q, v)
    return out


def main() -> None:
    from worker.policy import open_policy
    from training.export import MODELS_DIR

    parser = argparse.ArgumentParser()
    parser.add_argument("--per-object", type=int, default=300)
    parser.add_argument("--out", default="training/runs/getup/seated_poses.npz")
    parser.add_argument("--model", default=str(MODELS_DIR / "sit.onnx"))
    parser.add_argument("--front-start-share", type=float, default=0.0,
                        help="share of trials that start just in front of the seat instead of 1-5 m away")
    parser.add_argument("--max-rounds", type=int, default=20, help="rounds of 10 s trials at most")
    parser.add_argument("--split", choices=["train", "test"], default="train",
                        help="test: the held-out objects of `interscene eval getup --seated-db`")
    parser.add_argument("--seat-places", action="store_true",
                        help="one object per place of a sofa (SitTask.seat_places), for a get-up trained so")
    parser.add_argument("--fill", action="store_true",
                        help="keep the states already in --out and sample only the objects short of --per-object")
    args = parser.parse_args()
    policy = open_policy("sit", Path(args.model), threads=2)
    per_kind = split_objects_per_kind(args.split)
    options = dict(front_start_share=args.front_start_share, split=args.split, max_rounds=args.max_rounds,
                   objects_per_kind=per_kind, seat_places=args.seat_places)
    if args.fill:
        num_objects = len(SitTask(split=args.split, objects_per_kind=per_kind, seat_places=args.seat_places).objects)
        db = fill_database(load_seated_database(Path(args.out)), policy, args.per_object,
                           num_objects=num_objects, **options)
    else:
        db = sample_seated_poses(policy, per_object=args.per_object, **options)
    save_seated_database(db, Path(args.out))
    counts = [len(q) for q, _ in db.values()]
    print(f"{len(db)} objects, {sum(counts)} seated states (min {min(counts) if counts else 0} per object)"
          f" -> {args.out}")


if __name__ == "__main__":
    main()
