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
    )


def _export(args: argparse.Namespace) -> int:
    from services.exports import export_cli

    return export_cli(clip_path=args.clip, fmt=args.format, scene_path=args.scene, out=args.out,
                      resolution=args.resolution, fps=args.fps, quiet=args.quiet, quality=args.quality)


def _config_value(item: str) -> tuple[str, object]:
    """`--config KEY=VALUE`: a field of training.ppo_amp.AmpPpoConfig, VALUE parsed
    as the field's default is typed (tuples comma-separated)."""
    import dataclasses

    from training.ppo_amp import AmpPpoConfig

    key, sep, raw = item.partition("=")
    fields = {f.name: f for f in dataclasses.fields(AmpPpoConfig)}
    if not sep or key not in fields:
        raise SystemExit(f"--config {item!r}: expected KEY=VALUE with KEY one of {', '.join(fields)}")
    default = getattr(AmpPpoConfig(), key)
    try:
        if isinstance(default, bool):
            if raw.lower() not in ("true", "false", "1", "0"):
                raise ValueError(raw)
            return key, raw.lower() in ("true", "1")
        if isinstance(default, tuple):
            return key, tuple(type(default[0])(v) for v in raw.split(","))
        return key, type(default)(raw)
    except ValueError:
        raise SystemExit(f"--config {item!r}: {raw!r} is not a valid {type(default).__name__}") from None


def _config_overrides(args: argparse.Namespace) -> dict | None:
    out = dict(_config_value(item) for item in (args.config or []))
    if args.std_max:
        out["std_bounds"] = (0.005, args.std_max)
    if args.desired_kl:
        out["desired_kl"] = args.desired_kl
    return out or None


def _train(args: argparse.Namespace) -> int:
    from training.train import train_cli

    options = {}
    if args.iet is not None:
        options["iet_steps"] = None if args.iet == "off" else int(args.iet)
    if args.seated_db:
        options["seated_db"] = args.seated_db
    if args.seated_db_share is not None:
        options["seated_db_share"] = args.seated_db_share
    if args.start_distance:
        options["start_distance"] = tuple(args.start_distance)
    if args.lowering_share is not None:
        options["lowering_share"] = args.lowering_share
    if args.hold_seated_starts:
        options["hold_seated_starts"] = True
    if args.root_tracking:
        options["root_tracking"] = True
    if args.front_start_share is not None:
        options["front_start_share"] = args.front_start_share
    if args.clip_init_prob is not None:
        options["clip_init_prob"] = args.clip_init_prob
    if args.behind_start_share is not None:
        options["behind_start_share"] = args.behind_start_share
    if args.around_share is not None:
        options["around_share"] = args.around_share
    if args.route_reward:
        options["route_reward"] = True
    if args.precision_reward is not None:
        options["precision_reward"] = args.precision_reward
    if args.precision_vertical:
        options["precision_vertical"] = True
    if args.centring_reward is not None:
        options["centring_reward"] = args.centring_reward
    if args.iet_settle_speed is not None:
        options["iet_settle_speed"] = args.iet_settle_speed
    if args.penetration_penalty is not None:
        options["penetration_penalty"] = args.penetration_penalty
    if args.handover_db:
        options["handover_db"] = args.handover_db
    if args.handover_share is not None:
        options["handover_share"] = args.handover_share
    if args.slip_penalty is not None:
        options["slip_penalty"] = args.slip_penalty
    return train_cli(task=args.task, resume=args.resume, hours=args.hours,
                     iterations=args.iterations, run_dir=args.run_dir, seed=args.seed,
                     export=not args.no_export, task_options=options, init_from=args.init_from,
                     distill=args.distill, bc=args.bc, bc_steps=args.bc_steps,
                     config_overrides=_config_overrides(args),
                     new_discriminator=args.new_discriminator)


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
                        front_start=args.front, seated_db=args.seated_db, handover_db=args.handover_db)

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

    p = sub.add_parser("train", help="train a policy (follow, sit, getup)")
    p.add_argument("task", choices=["follow", "sit", "getup"])
    p.add_argument("--resume", action="store_true")
    p.add_argument("--hours", type=float, default=None)
    p.add_argument("--iterations", type=int, default=None)
    p.add_argument("--run-dir", default=None)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--iet", default=None, help="sit/getup: interaction early termination steps, or 'off'")
    p.add_argument("--seated-db", default=None, help="getup: seated states from training/seated_poses.py")
    p.add_argument("--seated-db-share", type=float, default=None,
                   help="getup: share of starts from the database on the objects it covers (default 1; "
                        "the rest from the aligned seated clip frames)")
    p.add_argument("--no-export", action="store_true", help="don't refresh models/ (ablation runs)")
    p.add_argument("--start-distance", type=float, nargs=2, default=None, metavar=("MIN", "MAX"),
                   help="sit: standing starts this far from the object (default 1 5; the eval's range)")
    p.add_argument("--lowering-share", type=float, default=None,
                   help="sit: share of clip starts drawn from the turn and lowering onto the seat (default 0: uniform)")
    p.add_argument("--hold-seated-starts", action="store_true",
                   help="sit: episodes that start seated run to their end without IET (they teach holding the seat)")
    p.add_argument("--root-tracking", action="store_true",
                   help="sit/getup: the imitation reward of clip starts also tracks the aligned clip's root")
    p.add_argument("--front-start-share", type=float, default=None,
                   help="sit: share of standing starts just in front of the seat, any heading (default 0)")
    p.add_argument("--clip-init-prob", type=float, default=None,
                   help="sit/getup: share of resets from the reference clips aligned to the seat (sit default 0.7; "
                        "the rest stand, 1-5 m away or in front of the seat)")
    p.add_argument("--behind-start-share", type=float, default=None,
                   help="sit: share of the 1-5 m standing starts placed behind the seat, within 60 degrees "
                        "of its back (default 0: uniform bearing)")
    p.add_argument("--around-share", type=float, default=None,
                   help="sit: share of the clip starts outside the lowering drawn from the walk round the "
                        "object of the around clips (default 0: uniform over the clips' frames)")
    p.add_argument("--route-reward", action="store_true",
                   help="sit: r_far and the near bonus follow the way round a chair's or sofa's back to "
                        "its front, not the straight line to the seat")
    p.add_argument("--precision-reward", type=float, default=None,
                   help="sit: weight of a horizontal precision term, exp(-200 |target_xy - root_xy|^2), "
                        "added within sqrt(0.5) m of the seat (default 0: the paper's reward)")
    p.add_argument("--precision-vertical", action="store_true",
                   help="sit: the precision term measures the 3D error to the target, not the horizontal")
    p.add_argument("--centring-reward", type=float, default=None,
                   help="sit: weight of a sharp horizontal term, exp(-2000 |target_xy - root_xy|^2), added "
                        "within sqrt(0.5) m of the seat (default 0)")
    p.add_argument("--iet-settle-speed", type=float, default=None,
                   help="sit: IET counts only steps within the radius where the root moves slower than "
                        "this (m/s), so training episodes reach the settled seat (default: the paper's count)")
    p.add_argument("--penetration-penalty", type=float, default=None,
                   help="sit: weight of a penalty on contact with the object deeper than 1 cm, full at 3 cm "
                        "(default 0: the paper's reward)")
    p.add_argument("--handover-db", default=None,
                   help="follow: get-up hand-over states from training/handover_states.py")
    p.add_argument("--handover-share", type=float, default=None,
                   help="follow: share of episodes that start from --handover-db, stand, and walk away "
                        "as the service does after a get-up (default 0)")
    p.add_argument("--slip-penalty", type=float, default=None,
                   help="follow: weight of a penalty on foot-box corners sliding on the floor "
                        "(training/tasks/follow.py:foot_slip_term; default 0)")
    p.add_argument("--init-from", default=None,
                   help="fresh run: start the actor from another task's checkpoint "
                        "(e.g. training/runs/follow/checkpoint.pt for sit)")
    p.add_argument("--distill", action="store_true",
                   help="sit, with --init-from a follow checkpoint: that policy also teaches the approach")
    p.add_argument("--std-max", type=float, default=None,
                   help="cap on the exploration noise (action units); a resumed run keeps its own")
    p.add_argument("--desired-kl", type=float, default=None,
                   help="KL step the learning rate is adapted to (a smaller noise makes the same step a larger KL)")
    p.add_argument("--config", action="append", metavar="KEY=VALUE",
                   help="set a hyperparameter of training.ppo_amp.AmpPpoConfig (repeatable; a resumed run keeps "
                        "its own otherwise), e.g. --config disc_grad_penalty=50")
    p.add_argument("--bc", action="store_true",
                   help="with --init-from (or --resume): then behaviour-clone the task's reference clips")
    p.add_argument("--bc-steps", type=int, default=1500, help="regression steps of --bc")
    p.add_argument("--new-discriminator", action="store_true",
                   help="with --resume: start a fresh discriminator (the reference transitions changed)")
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
