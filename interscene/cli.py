"""The one command-line entry point, `interscene`.

Each subcommand parses its own options here and hands them to a plain function in
the module that owns the work; imports are lazy so `interscene serve` never pulls
in torch and `interscene train` never pulls in FastAPI.
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path
import sys


def _serve(args: argparse.Namespace) -> int:
    from api.app import serve

    serve(host=args.host, port=args.port)
    return 0


def _worker(args: argparse.Namespace) -> int:
    from worker.main import run_worker

    run_worker(name=args.name, max_jobs=args.max_jobs)
    return 0


def _planner(args: argparse.Namespace) -> int:
    from planner.service import serve

    serve(host=args.host, port=args.port)
    return 0


def _submit(args: argparse.Namespace) -> int:
    from interscene.client import submit_cli

    return submit_cli(scene=args.scene, instruction=args.instruction, server=args.server, api_key=args.api_key,
                      seed=args.seed, max_seconds=args.max_seconds, wait=args.wait, out_dir=args.out,
                      formats=args.formats, timeout=args.timeout, quiet=args.quiet)


def _webhooks(args: argparse.Namespace) -> int:
    from services.webhooks import run_webhooks

    return run_webhooks()


def _synthesize(args: argparse.Namespace) -> int:
    from worker.pipeline import synthesize_cli

    return synthesize_cli(
        scene_path=args.scene,
        instruction_path=args.instruction,
        out_dir=args.out,
        seed=args.seed,
        max_seconds=args.max_seconds,
        formats=args.formats,
        progress=not args.quiet,
        speed=args.speed,
        style=args.style,
    )


def _export(args: argparse.Namespace) -> int:
    from services.exports import export_cli

    return export_cli(clip_path=args.clip, fmt=args.format, scene_path=args.scene, out=args.out,
                      resolution=args.resolution, fps=args.fps, quiet=args.quiet, quality=args.quality)


def _train(args: argparse.Namespace) -> int:
    from training.recipes import RecipeError
    from training.train import train_cli

    overrides = [*args.overrides, *([f"ppo.seed={args.seed}"] if args.seed is not None else [])]
    try:
        return train_cli(task=args.task, recipe=args.recipe, overrides=overrides, resume=args.resume,
                         hours=args.hours, iterations=args.iterations, run_dir=args.run_dir,
                         export=not args.no_export)
    except RecipeError as exc:  # raised while the recipe is checked, before anything is built
        raise SystemExit(f"train {args.task}: {exc}") from None


def _ship(args: argparse.Namespace) -> int:
    from training.export import ship_checkpoint
    from training.train import RUNS

    checkpoint = Path(args.checkpoint) if args.checkpoint else RUNS / args.task / "checkpoint.pt"
    if not checkpoint.exists():
        raise SystemExit(f"checkpoint: no file {checkpoint}")
    entry = ship_checkpoint(args.task, checkpoint)
    print(json.dumps({k: entry[k] for k in ("file", "env_steps", "iteration", "train_hours", "sha256")
                      if k in entry}))
    return 0


def _eval(args: argparse.Namespace) -> int:
    from training.evaluate import _model_path, eval_cli

    if args.task == "style":  # `interscene eval style TASK`: the held-out style score
        if not args.style_task:
            raise SystemExit("eval style: name the task (follow, sit or getup)")
        args.task, style = args.style_task, True
    elif args.style_task:
        raise SystemExit(f"eval {args.task}: unexpected argument {args.style_task!r}")
    else:
        style = False

    def run(model: str | None) -> int:
        if style:
            from training.style_score import style_cli

            return style_cli(args.task, _model_path(args.task, model), trials=args.trials, seed=args.seed,
                             as_json=args.json, seated_db=args.seated_db)
        return eval_cli(task=args.task, trials=args.trials, seed=args.seed,
                        as_json=args.json, model=model, start_distance=args.start_distance,
                        front_start=args.front, seated_db=args.seated_db, handover_db=args.handover_db,
                        seat_places=args.seat_places, family=args.family, target_offset=args.target_offset)

    if not args.checkpoint:
        return run(args.model)
    if args.model:
        raise SystemExit("--model and --checkpoint: give one")
    import tempfile

    from training.export import export_checkpoint

    with tempfile.TemporaryDirectory() as tmp:  # the run's training state, exported for this eval only
        out = Path(tmp) / f"{args.task}.onnx"
        export_checkpoint(Path(args.checkpoint), out)
        return run(str(out))


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="interscene", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("serve", help="run the REST API (FastAPI on uvicorn)")
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=int, default=8000)
    p.set_defaults(func=_serve)

    p = sub.add_parser("worker", help="run a simulation worker on the Redis queue")
    p.add_argument("--name", default=None, help="consumer name (default: host-pid)")
    p.add_argument("--max-jobs", type=int, default=None, help="exit after this many jobs")
    p.set_defaults(func=_worker)

    p = sub.add_parser("planner", help="run the path planner as an HTTP service")
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=int, default=8001)
    p.set_defaults(func=_planner)

    p = sub.add_parser("submit", help="submit a job to a server (and wait, download its clip)")
    p.add_argument("scene", help="scene JSON file")
    p.add_argument("instruction", help="instruction JSON file")
    p.add_argument("--server", default=None,
                   help="API base URL (default $INTERSCENE_SERVER, else http://127.0.0.1:8000)")
    p.add_argument("--api-key", default=None, help="API key (default $INTERSCENE_API_KEY)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--max-seconds", type=float, default=None)
    p.add_argument("--wait", action="store_true", help="wait for the job and download its clip")
    p.add_argument("-o", "--out", default=None, help="with --wait: folder for clip.<format> and record.json")
    p.add_argument("--formats", default="npz,json", help="comma-separated formats to produce and download")
    p.add_argument("--timeout", type=float, default=None, help="with --wait: give up after this many seconds")
    p.add_argument("-q", "--quiet", action="store_true")
    p.set_defaults(func=_submit)

    p = sub.add_parser("webhooks", help="run a webhook sender (workers run one too)")
    p.set_defaults(func=_webhooks)

    p = sub.add_parser("synthesize", help="embedded mode: run the whole pipeline in-process")
    p.add_argument("scene")
    p.add_argument("instruction")
    p.add_argument("-o", "--out", required=True)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--max-seconds", type=float, default=None)
    p.add_argument("--formats", default="npz,json", help="comma-separated: npz, json, bvh, glb, mp4")
    p.add_argument("--speed", type=float, default=None, help="walking speed, m/s (options.speed)")
    p.add_argument("--style", default=None, help="options.style: default, brisk or relaxed")
    p.add_argument("-q", "--quiet", action="store_true")
    p.set_defaults(func=_synthesize)

    p = sub.add_parser("export", help="convert a clip (npz or json) to bvh, glb, mp4, json or npz")
    p.add_argument("clip", help="clip.npz or clip.json")
    p.add_argument("--format", required=True, choices=["bvh", "glb", "mp4", "json", "npz"])
    p.add_argument("--scene", default=None, help="the scene JSON (objects in glb/mp4)")
    p.add_argument("-o", "--out", default=None, help="output file or folder (default: next to the clip)")
    p.add_argument("--resolution", default="640x360", help="mp4: WIDTHxHEIGHT, both even")
    p.add_argument("--fps", type=float, default=30.0, help="mp4: frames per second")
    p.add_argument("--quality", default="fast", choices=["fast", "full"],
                   help="mp4: fast (default: no shadows or multisampling) or full (shadows, 4x multisampling; slower)")
    p.add_argument("-q", "--quiet", action="store_true")
    p.set_defaults(func=_export)

    p = sub.add_parser("train", help="train a policy (follow, sit, getup) from a recipe")
    p.add_argument("task", choices=["follow", "sit", "getup"])
    p.add_argument("--recipe", default=None,
                   help="TOML file with the run's warm start, task options and hyperparameters "
                        "(training/recipes/TASK.toml: the shipped policy's; default: every default)")
    p.add_argument("--set", action="append", default=[], dest="overrides", metavar="SECTION.KEY=VALUE",
                   help="override one recipe value (repeatable): a field of [start] (training.train.WarmStart), "
                        "[task] (the task dataclass) or [ppo] (training.ppo_amp.AmpPpoConfig); VALUE a TOML "
                        "literal, a bare word a string, 'none' for None; e.g. --set task.precision_reward=0.5 "
                        "--set ppo.std_bounds=[0.005,0.04] --set start.init_from=training/runs/follow/checkpoint.pt")
    p.add_argument("--resume", action="store_true",
                   help="continue the run dir's checkpoint as it stands, when it has one, in place of the "
                        "recipe's [start]")
    p.add_argument("--hours", type=float, default=None)
    p.add_argument("--iterations", type=int, default=None)
    p.add_argument("--run-dir", default=None, help="default: training/runs/TASK")
    p.add_argument("--seed", type=int, default=None, help="the same as --set ppo.seed=N")
    p.add_argument("--no-export", action="store_true", help="don't refresh models/ (ablation runs)")
    p.set_defaults(func=_train)

    p = sub.add_parser("ship", help="export a training checkpoint to models/ and register it in the manifest")
    p.add_argument("task", choices=["follow", "sit", "getup"])
    p.add_argument("--checkpoint", default=None, help="default: training/runs/TASK/checkpoint.pt")
    p.set_defaults(func=_ship)

    p = sub.add_parser("eval", help="evaluate a policy over held-out trials")
    p.add_argument("task", choices=["follow", "sit", "getup", "style"],
                   help="a policy's eval, or `style TASK`: the held-out style score")
    p.add_argument("style_task", nargs="?", choices=["follow", "sit", "getup"], default=None)
    p.add_argument("--trials", type=int, default=1024)
    p.add_argument("--seed", type=int, default=11)
    p.add_argument("--json", action="store_true")
    p.add_argument("--model", default=None, help="ONNX file (default: from models/manifest.json)")
    p.add_argument("--checkpoint", default=None,
                   help="a training checkpoint (e.g. training/runs/sit/checkpoint.pt) instead of an ONNX file")
    p.add_argument("--start-distance", type=float, nargs=2, default=None, metavar=("MIN", "MAX"),
                   help="sit: stand this far from the object instead of 1-5 m (a diagnostic)")
    p.add_argument("--front", action="store_true",
                   help="sit: start 0.25-0.7 m in front of the seat at any heading, where the service's "
                        "walk hands over (a diagnostic)")
    p.add_argument("--seated-db", default=None,
                   help="getup: start from the sit policy's seated states on the test objects "
                        "(python -m training.seated_poses --split test) instead of seated clip frames")
    p.add_argument("--seat-places", action="store_true",
                   help="sit, getup: every place of a held-out sofa (its cushions) is a trial object, "
                        "measured against that place")
    p.add_argument("--target-offset", type=float, default=None, metavar="M",
                   help="sit: the root target M metres above the seat top instead of the service's "
                        "(simulation.furniture.SIT_TARGET_OFFSET; a policy trained with another task.target_offset)")
    p.add_argument("--family", default=None, metavar="FAMILY",
                   help="sit, getup: only this family's held-out objects: chair, stool or sofa (today's objects "
                        "of that kind), or an upholstered family of simulation.upholstered (cushion_sofa, loveseat, "
                        "chaise_sofa, corner_sofa, club_armchair, ottoman, dining_chair), every place of each "
                        "test piece a trial object measured against that place")
    p.add_argument("--handover-db", default=None,
                   help="follow: start where the get-up hands over on the test objects (python -m "
                        "training.handover_states --split test), stand and walk away as the service does")
    p.set_defaults(func=_eval)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    return int(args.func(args) or 0)


if __name__ == "__main__":
    sys.exit(main())
