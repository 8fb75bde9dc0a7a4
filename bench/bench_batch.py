"""Batch throughput: one POST /v1/batches of 200 short jobs over examples/living_room
(13 boxes and furniture plus an embedded mesh, so the scene build includes a convex
decomposition), run by 1 and then 2 worker processes.

Starts a throwaway redis-server, `interscene serve` and the workers (each run with a
fresh key prefix and an empty mesh hull cache, so the decomposition happens inside
the measured run), submits the batch, waits for it and reports from the job records:

  jobs/min        jobs / (last finished_at - first started_at)
  worker busy     sum over jobs of finished_at - started_at (what a worker spent on it:
                  loading the request, the pipeline, storing the clip, Redis)
  scene share     sum of the pipeline's timings.scene_s (checks + the scene model: a
                  cache hit, or the build with the decomposition) / worker busy;
                  target < 2 %
  scene builds    jobs that built the model (metrics.scene_cache == "miss"): at most
                  one per worker; their scene_build_s
  hit ms          median scene_s of the other jobs (the content-hash cache hit)
  hulls           entries in the shared hull cache afterwards (1: decomposed once)

    .venv/bin/python bench/bench_batch.py [--jobs 200] [--workers 1,2] [--instruction walk|idle] [--json]

Instructions: "walk" (default; half the jobs walk_to 1 m, half idle 1 s) or "idle"
(idle 1 s / 2 s only: the shortest jobs there are, ~30-50 ms of worker time each, a
worst case for the scene share since the one build per worker and the ~0.3 ms
cache hit per job are then compared with almost nothing).

Policy: models/ when it has a follow policy (INTERSCENE_MODELS_DIR), else the
stand-in of worker.stub_policy (holds the standing pose; idles succeed). With the
stand-in a walk ends in a step timeout (failed, partial clip): the run still
measures throughput, not motion quality. The numbers depend on what else the
machine runs; they are reported, not enforced (--strict exits 1 over the target).
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import time
import uuid
from pathlib import Path

from netwait import free_port, http_json, wait_port  # bench/netwait.py

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))
TARGET_SCENE_SHARE = 0.02

INSTRUCTIONS = {
    "idle": [{"actions": [{"do": "idle", "seconds": 1.0}]}, {"actions": [{"do": "idle", "seconds": 2.0}]}],
    "walk": [{"actions": [{"do": "walk_to", "position": [1.6, 1.8]}]},
             {"actions": [{"do": "idle", "seconds": 1.0}]}],
}


def ts(v) -> float:
    """A JobRecord time (ISO 8601 as the API writes it) as epoch seconds."""
    from datetime import datetime

    return float(v) if isinstance(v, (int, float)) else datetime.fromisoformat(v).timestamp()


def stop(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(20)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(5)


def models_dir(tmp: Path) -> tuple[str, str]:
    real = Path(os.environ.get("INTERSCENE_MODELS_DIR") or REPO / "models")
    why = "no follow policy"
    try:
        from worker.policy import PolicySet

        if "follow" in PolicySet.load(real, use_cache=False):
            return str(real), f"trained ({real})"
    except Exception as exc:  # a manifest that does not fit the code (training moved on)
        why = str(exc)
    print(f"note: not using {real}: {why}", file=sys.stderr)
    from worker.stub_policy import write_hold_policy

    return str(write_hold_policy(tmp / "stub-models")), "stand-in (worker.stub_policy: holds the standing pose)"


def run(n_workers: int, n_jobs: int, instructions: list, redis_url: str, models: str, tmp: Path) -> dict:
    run_dir = tmp / f"run-{n_workers}w-{uuid.uuid4().hex[:6]}"
    run_dir.mkdir()
    env = dict(os.environ)
    env.update({"REDIS_URL": redis_url, "INTERSCENE_KEY_PREFIX": f"bench{uuid.uuid4().hex[:8]}",
                "INTERSCENE_STORAGE_DIR": str(run_dir / "results"), "INTERSCENE_CACHE_DIR": str(run_dir / "cache"),
                "INTERSCENE_MODELS_DIR": models, "INTERSCENE_ACCESS_LOG": "0", "INTERSCENE_LOG_LEVEL": "WARNING",
                "INTERSCENE_MAX_BATCH_JOBS": str(max(1000, n_jobs)), "PYTHONUNBUFFERED": "1",
                "OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"})
    env.pop("INTERSCENE_API_KEYS", None)
    cli = [sys.executable, "-m", "interscene.cli"]
    procs = []
    try:
        workers = []
        for i in range(n_workers):
            log = open(run_dir / f"worker-{i}.log", "wb")
            wenv = dict(env, INTERSCENE_LOG_LEVEL="INFO")
            workers.append(subprocess.Popen(cli + ["worker", "--name", f"bench-w{i}"], cwd=REPO, env=wenv,
                                            stdout=log, stderr=subprocess.STDOUT))
        procs += workers
        port = free_port()
        api = subprocess.Popen(cli + ["serve", "--port", str(port)], cwd=REPO, env=env,
                               stdout=open(run_dir / "serve.log", "wb"), stderr=subprocess.STDOUT)
        procs.append(api)
        wait_port(port, 60.0, proc=api)
        base = f"http://127.0.0.1:{port}"
        deadline = time.monotonic() + 120
        while not all("started (queue" in (run_dir / f"worker-{i}.log").read_text(errors="replace")
                      for i in range(n_workers)):
            if time.monotonic() > deadline:
                raise RuntimeError("workers did not start")
            time.sleep(0.2)
        scene = json.loads((REPO / "examples" / "living_room" / "scene.json").read_text())
        per = max(1, n_jobs // len(instructions))
        body = {"scene": scene, "instructions": instructions, "seeds": {"start": 0, "count": per},
                "options": {"formats": ["npz", "json"]}}
        t_submit = time.time()
        batch = http_json("POST", f"{base}/v1/batches", body)
        t_submitted = time.time()
        while True:
            rec = http_json("GET", f"{base}/v1/batches/{batch['id']}")
            if rec["status"] == "finished":
                break
            time.sleep(0.5)
        t_done = time.time()
        jobs = [http_json("GET", f"{base}/v1/jobs/{j}") for j in rec["job_ids"]]
    finally:
        for p in procs:
            stop(p)
    done_jobs = [j for j in jobs if j.get("started_at") and j.get("finished_at")]
    started = [ts(j["started_at"]) for j in done_jobs]
    finished = [ts(j["finished_at"]) for j in done_jobs]
    busy = [f - s for s, f in zip(started, finished)]
    metrics = [j.get("metrics") or {} for j in jobs]
    timings = [m.get("timings") or {} for m in metrics]
    scene_s = sum(t.get("scene_s", 0.0) for t in timings)
    build_s = [t.get("scene_build_s", 0.0) for t, m in zip(timings, metrics) if m.get("scene_cache") == "miss"]
    pipeline_wall = sum(m.get("wall_s", 0.0) for m in metrics)
    span = max(finished) - min(started)
    hulls = list((run_dir / "cache" / "hulls").glob("*.npz"))
    return {
        "workers": n_workers, "jobs": len(jobs), "counts": rec["counts"],
        "submit_s": round(t_submitted - t_submit, 3),
        "span_s": round(span, 2), "jobs_per_min": round(len(jobs) / span * 60.0, 1),
        "end_to_end_s": round(t_done - t_submit, 2),
        "worker_busy_s": round(sum(busy), 3), "pipeline_wall_s": round(pipeline_wall, 3),
        "median_job_s": round(statistics.median(busy), 4),
        "scene_s": round(scene_s, 4), "scene_share": round(scene_s / sum(busy), 5),
        "median_scene_s_cached": round(statistics.median(
            [t.get("scene_s", 0.0) for t, m in zip(timings, metrics) if m.get("scene_cache") == "hit"] or [0.0]), 5),
        "scene_share_of_worker_wall": round(scene_s / (n_workers * span), 5),
        "scene_builds": len(build_s), "scene_build_s": [round(b, 4) for b in build_s],
        "hull_cache_entries": len(hulls),
        "simulated_s": round(sum(m.get("duration_s", 0.0) for m in metrics), 1),
        "first_error": next((j["error"] for j in jobs if j.get("error")), None),
    }


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, default=200)
    ap.add_argument("--workers", default="1,2")
    ap.add_argument("--instruction", choices=sorted(INSTRUCTIONS), default="walk")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--strict", action="store_true")
    args = ap.parse_args()
    redis_bin = shutil.which("redis-server") or "/usr/bin/redis-server"
    tmp = Path(tempfile.mkdtemp(prefix="bench-batch-"))
    port = free_port()
    rd = subprocess.Popen([redis_bin, "--port", str(port), "--bind", "127.0.0.1", "--save", "", "--appendonly", "no",
                           "--dir", str(tmp)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    results = []
    try:
        wait_port(port, 10, proc=rd)
        models, label = models_dir(tmp)
        for n in [int(x) for x in args.workers.split(",") if x.strip()]:
            results.append(run(n, args.jobs, INSTRUCTIONS[args.instruction], f"redis://127.0.0.1:{port}/0",
                               models, tmp))
    finally:
        stop(rd)
        shutil.rmtree(tmp, ignore_errors=True)
    if args.json:
        print(json.dumps({"policy": label, "instruction": args.instruction, "runs": results}, indent=2))
    else:
        print(f"batch of {args.jobs} jobs over examples/living_room ({args.instruction}); policy: {label}")
        print(f"{'workers':>7} {'jobs/min':>9} {'span s':>7} {'median job s':>12} {'busy s':>7} "
              f"{'scene s':>8} {'scene share':>11} {'builds':>6} {'build s':>14} {'hit ms':>6} {'hulls':>5}  counts")
        for r in results:
            print(f"{r['workers']:>7} {r['jobs_per_min']:>9.1f} {r['span_s']:>7.2f} {r['median_job_s']:>12.4f} "
                  f"{r['worker_busy_s']:>7.2f} {r['scene_s']:>8.4f} {100 * r['scene_share']:>10.2f}% "
                  f"{r['scene_builds']:>6} {','.join(map(str, r['scene_build_s'])):>14} "
                  f"{1000 * r['median_scene_s_cached']:>6.2f} {r['hull_cache_entries']:>5}  {r['counts']}")
            if r["first_error"]:
                print(f"        first error: {r['first_error'][:200]}")
        print(f"target: scene share < {100 * TARGET_SCENE_SHARE:.0f} % of worker time")
    worst = max(r["scene_share"] for r in results) if results else 0.0
    return 1 if args.strict and worst >= TARGET_SCENE_SHARE else 0


if __name__ == "__main__":
    sys.exit(main())
