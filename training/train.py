"""`interscene train follow|sit|getup`: train (or resume) a policy and export it.

A run is described by a recipe (training/recipes/<task>.toml for the shipped
policies): its warm start, task options and hyperparameters. Checkpoints overwrite
<run dir>/checkpoint.pt (training/runs/<task>/ by default) and carry the resolved
recipe, also written as <run dir>/recipe.toml; the log is <run dir>/log.jsonl;
every checkpoint also refreshes models/<task>.onnx and its manifest entry, which
names the recipe.
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

from training.export import MODELS_DIR, export_actor
from training.recipes import Recipe, RecipeError, apply_overrides, check_recipe, dump_recipe, read_recipe
from worker.policy import register_policy
from training.ppo_amp import AmpPpo, AmpPpoConfig

REPO = Path(__file__).resolve().parent.parent
RUNS = Path(__file__).parent / "runs"


def task_class(task: str) -> tuple[type, list[str]]:
    """(task dataclass, motion tags for the env's library)."""
    if task == "follow":
        from training.tasks.follow import FollowTask

        return FollowTask, ["locomotion", "idle"]
    if task == "sit":
        from training.tasks.sit import SitTask

        return SitTask, ["locomotion", "idle"]
    if task == "getup":
        from training.tasks.sit import GetUpTask

        return GetUpTask, ["locomotion", "idle"]
    raise SystemExit(f"task {task!r} is not trainable yet")


def make_task(task: str, **options):
    """(task object, motion tags for the env's library).
    `options` are fields of the task dataclass (e.g. iet_steps, seated_db)."""
    cls, tags = task_class(task)
    return cls(**options), tags


@dataclass
class WarmStart:
    """A recipe's [start]: where the trainer begins. Neither checkpoint: a fresh
    actor behaviour-cloned on the task's reference clips (`bc_steps` steps)."""
    # A checkpoint whose whole training state (actor, critic, discriminator,
    # counters) the run continues; a shipped policy's last stage continued its line.
    resume_from: str | None = None
    # Another task's checkpoint whose actor starts this one (AmpPpo.init_actor_from).
    init_from: str | None = None
    # With init_from (sit): that follow actor also teaches the approach to the seat
    # (training/distill.py).
    distill: bool = False
    # Behaviour-clone the task's reference clips after init_from or resume_from (with
    # distill: the teacher's approach and the clips' frames at once).
    bc: bool = False
    bc_steps: int = 1500
    # With resume_from: a fresh discriminator (after a change to the reference transitions).
    new_discriminator: bool = False

    def __post_init__(self):
        if self.resume_from and self.init_from:
            raise RecipeError("start.resume_from and start.init_from: give one")
        if self.distill and not self.init_from:
            raise RecipeError("start.distill needs start.init_from (the teacher's checkpoint)")
        if self.new_discriminator and not self.resume_from:
            raise RecipeError("start.new_discriminator needs start.resume_from (a fresh run's is new anyway)")
        for key in ("resume_from", "init_from"):
            if getattr(self, key) and not Path(getattr(self, key)).is_file():
                raise RecipeError(f"start.{key}: no file {getattr(self, key)}")


def recipe_sections(task: str) -> dict[str, type]:
    return {"start": WarmStart, "task": task_class(task)[0], "ppo": AmpPpoConfig}


def _repo_path(path: str | Path) -> str:
    """`path` relative to the repository when inside it (as the manifest names files), else absolute."""
    path = Path(path).resolve()
    return str(path.relative_to(REPO)) if path.is_relative_to(REPO) else str(path)


def load_recipe(task: str, path: str | Path | None = None, overrides: Sequence[str] = (),
                resume_from: Path | None = None) -> Recipe:
    """The checked recipe of a run of `task`: the file at `path` (none: every
    default) with the `overrides` ("SECTION.KEY=VALUE") applied. `resume_from`
    (--resume): a checkpoint the run continues as it stands, in place of the
    file's [start] (the overrides still apply). Raises RecipeError, naming the key,
    on anything that does not fit."""
    data = read_recipe(path) if path else {"policy": task}
    if path:
        data["source"] = _repo_path(path)
    if resume_from:
        data["start"] = {"resume_from": str(resume_from)}
    recipe = check_recipe(apply_overrides(data, overrides), task, recipe_sections(task))
    WarmStart(**recipe.values["start"])  # its own checks
    return recipe


def run_config(checkpoint: Path | None = None, overrides: dict | None = None) -> AmpPpoConfig:
    """The hyperparameters of a run: those `checkpoint` was trained with when the
    run continues one (fields added since take their defaults), else the defaults;
    then `overrides` (the recipe's [ppo])."""
    import dataclasses

    import torch

    fields = {f.name for f in dataclasses.fields(AmpPpoConfig)}
    values: dict = {}
    if checkpoint and Path(checkpoint).exists():
        saved = torch.load(checkpoint, weights_only=False).get("config", {})
        values = {k: tuple(v) if isinstance(v, list) else v for k, v in saved.items() if k in fields}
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


def export_policy(trainer: AmpPpo, task: str, models_dir: Path = MODELS_DIR, recipe: str | None = None) -> dict:
    """Write the trainer's actor as models_dir/<task>.onnx and register it; the
    entry names `recipe` (the recipe file the run came from) when there is one."""
    path = models_dir / f"{task}.onnx"
    diff = export_actor(trainer.actor, trainer.env.obs_dim, path)
    return register_policy(task, path, {
        "iteration": trainer.iteration, "env_steps": trainer.env_steps,
        "train_hours": round(trainer.train_seconds / 3600, 3), "onnx_max_abs_diff": diff,
        **({"recipe": recipe} if recipe else {}),
    })


def warm_start(trainer: AmpPpo, task: str, steps: int = 1500) -> None:
    """Behaviour-clone the reference motions into the fresh actor (see training/bc.py)."""
    from training.bc import bc_dataset, pretrain_actor

    task_obj = trainer.env.task
    obs, actions = bc_dataset(task_obj.bc_motions(trainer.env.motion_lib), task_obj.demo_goals)
    loss = pretrain_actor(trainer.actor, obs, actions, steps=steps, seed=trainer.cfg.seed)
    print(f"behaviour-cloning warm start: {len(obs)} reference frames, final loss {loss:.2e}")


def begin(trainer: AmpPpo, task: str, start: WarmStart) -> None:
    """Put the fresh trainer where the recipe's [start] says the run begins."""
    if start.resume_from:
        trainer.load(Path(start.resume_from), discriminator=not start.new_discriminator)
        print(f"continued {start.resume_from} at iteration {trainer.iteration}, {trainer.env_steps:,} env-steps"
              + (" with a new discriminator" if start.new_discriminator else ""))
        if start.bc:  # a nudge towards the clips of a run that has not found them by itself
            warm_start(trainer, task, steps=start.bc_steps)
    elif start.init_from:
        from simulation.observations import CHARACTER_STATE_DIM

        trainer.init_actor_from(Path(start.init_from), CHARACTER_STATE_DIM)
        print(f"actor initialised from {start.init_from} (character-state inputs)")
        if start.distill:
            from training.bc import bc_dataset
            from training.distill import distill_warm_start

            task_obj = trainer.env.task
            # With `bc` the clips' frames join the teacher's: the approach from the
            # teacher, the turn and the lowering onto the seat from the clips.
            extra = (bc_dataset(task_obj.bc_motions(trainer.env.motion_lib), task_obj.demo_goals)
                     if start.bc else None)
            loss = distill_warm_start(trainer, Path(start.init_from), extra=extra)
            print(f"approach distilled from {start.init_from}{' with the clips' if start.bc else ''}: "
                  f"final loss {loss:.2e}")
        elif start.bc:
            warm_start(trainer, task, steps=start.bc_steps)
    else:
        warm_start(trainer, task, steps=start.bc_steps)


def train_cli(task: str, recipe: str | Path | None = None, overrides: Sequence[str] = (),
              resume: bool = False, hours: float | None = None, iterations: int | None = None,
              run_dir: str | Path | None = None, export: bool = True) -> int:
    """Train `task` from `recipe` (a TOML file; none: every default) with the
    `overrides` ("SECTION.KEY=VALUE") applied. `resume`: continue the run dir's
    checkpoint as it stands, when it has one, in place of the recipe's [start]. A
    run refuses a run dir whose checkpoint it would overwrite without continuing it."""
    run = Path(run_dir) if run_dir else RUNS / task
    own = run / "checkpoint.pt"
    recipe = load_recipe(task, recipe, overrides, resume_from=own if resume and own.exists() else None)
    start = WarmStart(**recipe.values["start"])
    continued = Path(start.resume_from) if start.resume_from else None
    if own.exists() and (continued is None or continued.resolve() != own.resolve()):
        raise SystemExit(f"{run} holds a checkpoint this run would overwrite: continue it with --resume, "
                         f"or give another --run-dir")
    cfg = run_config(continued, recipe.values["ppo"])
    trainer = build_trainer(task, run, cfg=cfg, task_options=recipe.values["task"])
    (run / "recipe.toml").write_text(dump_recipe(recipe.data))
    begin(trainer, task, start)
    source = recipe.data.get("source")

    trainer.checkpoint_extra = {"recipe": recipe.data}
    trainer.train(iterations=iterations, hours=hours,
                  on_checkpoint=(lambda t: export_policy(t, task, recipe=source)) if export else None)
    trainer.env.close()
    return 0

