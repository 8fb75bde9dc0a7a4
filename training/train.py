"""`interscene train follow|sit|getup`: train (or resume) a policy and export it.

Checkpoints overwrite training/runs/<task>/checkpoint.pt; the log is
training/runs/<task>/log.jsonl; every checkpoint also refreshes models/<task>.onnx
and its manifest entry.
"""
from __future__ import annotations

from pathlib import Path

from training.export import MODELS_DIR, export_actor
from worker.policy import register_policy
from training.ppo_amp import AmpPpo, AmpPpoConfig

RUNS = Path(__file__).parent / "runs"


def make_task(task: str, **options):
    """(task object, motion tags for the env's library).
    `options` are fields of the task dataclass (e.g. iet_steps, seated_db)."""
    if task == "follow":
        from training.tasks.follow import FollowTask

        return FollowTask(**options), ["locomotion", "idle"]
    if task == "sit":
        from training.tasks.sit import SitTask

        return SitTask(**options), ["locomotion", "idle"]
    if task == "getup":
        from training.tasks.sit import GetUpTask

        return GetUpTask(**options), ["locomotion", "idle"]
    raise SystemExit(f"task {task!r} is not trainable yet")


def run_config(run_dir: Path, seed: int = 0, overrides: dict | None = None) -> AmpPpoConfig:
    """The hyperparameters of a run: those its checkpoint was trained with when it
    has one (a resumed run keeps them; fields added since take their defaults),
    else the defaults; then `overrides` (e.g. from the command line)."""
    import dataclasses

    import torch

    fields = {f.name: f for f in dataclasses.fields(AmpPpoConfig)}
    values: dict = {"seed": seed}
    ckpt = Path(run_dir) / "checkpoint.pt"
    if ckpt.exists():
        saved = torch.load(ckpt, weights_only=False).get("config", {})
        for k, v in saved.items():
            if k in fields:
                values[k] = tuple(v) if isinstance(v, list) else v
    values.update(overrides or {})
    return AmpPpoConfig(**values)


def build_trainer(task: str, run_dir: Path, seed: int = 0, cfg: AmpPpoConfig | None = None,
                  task_options: dict | None = None) -> AmpPpo:
    from training.env import BatchedEnv
    from training.motion_lib import MotionLibrary

    task_obj, tags = make_task(task, **(task_options or {}))
    cfg = cfg or AmpPpoConfig(seed=seed)
    lib = MotionLibrary.from_dir(tags=tuple(tags))
    env = BatchedEnv(task_obj, lib, cfg.num_envs)
    demo = task_obj.demo_amp(lib) if hasattr(task_obj, "demo_amp") else lib.amp_transitions()
    return AmpPpo(cfg, env, demo, run_dir)


def export_policy(trainer: AmpPpo, task: str, models_dir: Path = MODELS_DIR) -> dict:
    path = models_dir / f"{task}.onnx"
    diff = export_actor(trainer.actor, trainer.env.obs_dim, path)
    return register_policy(task, path, {
        "iteration": trainer.iteration, "env_steps": trainer.env_steps,
        "train_hours": round(trainer.train_seconds / 3600, 3), "onnx_max_abs_diff": diff,
    })


def warm_start(trainer: AmpPpo, task: str, steps: int = 1500) -> None:
    """Behaviour-clone the reference motions into the fresh actor (see training/bc.py)."""
    from training.bc import bc_dataset, pretrain_actor

    task_obj = trainer.env.task
    obs, actions = bc_dataset(task_obj.bc_motions(trainer.env.motion_lib), task_obj.demo_goals)
    loss = pretrain_actor(trainer.actor, obs, actions, steps=steps, seed=trainer.cfg.seed)
    print(f"behaviour-cloning warm start: {len(obs)} reference frames, final loss {loss:.2e}")


def train_cli(task: str, resume: bool = False, hours: float | None = None,
              iterations: int | None = None, run_dir: str | None = None, seed: int = 0,
              export: bool = True, task_options: dict | None = None,
              init_from: str | None = None, distill: bool = False, bc: bool = False,
              config_overrides: dict | None = None, bc_steps: int = 1500,
              new_discriminator: bool = False) -> int:
    """`init_from`: a checkpoint of another task whose actor starts this one (see
    AmpPpo.init_actor_from); with `distill` (sit), that follow actor then also
    teaches the approach to the seat (training/distill.py); with `bc` the copied
    actor is then behaviour-cloned on the task's clips (get-up: the balance of the
    walker, the motion of the clips); `distill` and `bc` together regress onto the
    teacher's approach and the clips' frames at once (sit). Without `init_from` a fresh run is
    behaviour-cloned on the reference clips; a resumed run is with `bc`
    (`bc_steps` regression steps). `new_discriminator`: a resumed run starts a fresh
    discriminator (after a change to the reference transitions)."""
    run = Path(run_dir) if run_dir else RUNS / task
    cfg = run_config(run, seed, config_overrides) if resume else AmpPpoConfig(seed=seed, **(config_overrides or {}))
    trainer = build_trainer(task, run, seed, cfg=cfg, task_options=task_options)
    if resume and (run / "checkpoint.pt").exists():
        trainer.load(discriminator=not new_discriminator)
        print(f"resumed {task} at iteration {trainer.iteration}, {trainer.env_steps:,} env-steps"
              + (" with a new discriminator" if new_discriminator else ""))
        if bc:  # a nudge towards the clips of a run that has not found them by itself
            warm_start(trainer, task, steps=bc_steps)
    elif init_from:
        from simulation.observations import CHARACTER_STATE_DIM

        trainer.init_actor_from(Path(init_from), CHARACTER_STATE_DIM)
        print(f"actor initialised from {init_from} (character-state inputs)")
        if distill:
            from training.bc import bc_dataset
            from training.distill import distill_warm_start

            task_obj = trainer.env.task
            # With `bc` the clips' frames join the teacher's: the approach from the
            # teacher, the turn and the lowering onto the seat from the clips.
            extra = bc_dataset(task_obj.bc_motions(trainer.env.motion_lib), task_obj.demo_goals) if bc else None
            loss = distill_warm_start(trainer, Path(init_from), extra=extra)
            print(f"approach distilled from {init_from}{' with the clips' if bc else ''}: final loss {loss:.2e}")
        elif bc:
            warm_start(trainer, task, steps=bc_steps)
    else:
        warm_start(trainer, task)
    trainer.train(iterations=iterations, hours=hours,
                  on_checkpoint=(lambda t: export_policy(t, task)) if export else None)
    trainer.env.close()
    return 0
