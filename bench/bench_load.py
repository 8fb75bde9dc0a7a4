"""Load test of the API on loopback with wrk: submit, status and download at the
same time for --duration seconds, while workers (stand-in hold policy) are kept
saturated by the submitted jobs.

    python bench/bench_load.py [--duration 60] [--workers 2] [--connections 4] [--json out.json]

Starts its own redis-server (free port, no persistence), `interscene serve` and
the workers, all on 127.0.0.1, and stops them all at the end. Reports per
endpoint: requests/s, p50/p99 latency, errors (socket errors + non-2xx/3xx), and
whether the API stayed responsive (status p99 under --status-p99-ms, default 50)
with the workers busy the whole time. With --check, exit code 1 when that check fails.
Needs wrk (apt-get install -y wrk) and the `onnx` package (dev extras).
"""
from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx

from netwait import free_port, wait_port  # bench/netwait.py

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

SCENE = {"version": 1, "objects": [{"id": "chair1", "kind": "chair", "pose": {"position": [2.5, 0.0, 0.0],
                                                                            "yaw_deg": 180}}],
         "character": {"position": [0.0, 0.0], "yaw_deg": 0}}
JOB = {"scene": SCENE, "instruction": {"actions": [{"do": "idle", "seconds": 1.0}]}, "options": {"seed": 0}}


WRK_SUBMIT = """wrk.method = "POST"
wrk.headers["Content-Type"] = "application/json"
wrk.body = [[%s]]
"""

_UNITS = {"us": 1e-3, "ms": 1.0, "s": 1e3, "m": 6e4}


def _ms(text: str) -> float:
    m = re.match(r"([\d.]+)(us|ms|s|m)$", text)
    return float(m.group(1)) * _UNITS[m.group(2)] if m else float("nan")


def parse_wrk(out: str) -> dict:
    res: dict = {}
    m = re.search(r"(\d+) requests in ([\d.]+)(\w+)", out)
    if m:
        res["requests"] = int(m.group(1))
    m = re.search(r"Requests/sec:\s+([\d.]+)", out)
    res["rps"] = float(m.group(1)) if m else 0.0
    for p in ("50", "99"):
        m = re.search(rf"^\s+{p}(?:\.000)?%\s+([\d.]+\w+)", out, re.M)
        res[f"p{p}_ms"] = round(_ms(m.group(1)), 2) if m else None
    errors = 0
    m = re.search(r"Socket errors: connect (\d+), read (\d+), write (\d+), timeout (\d+)", out)
    if m:
        errors += sum(int(x) for x in m.groups())
    m = re.search(r"Non-2xx or 3xx responses: (\d+)", out)
    if m:
        errors += int(m.group(1))
    res["errors"] = errors
    return res


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--duration", type=float, default=60.0, help="seconds of load (default 60)")
    ap.add_argument("--workers", type=int, default=2, help="simulation workers (default 2)")
    ap.add_argument("--connections", type=int, default=4, help="wrk connections per endpoint (default 4)")
    ap.add_argument("--status-p99-ms", type=float, default=50.0)
    ap.add_argument("--endpoints", default="submit,status,download",
                    help="which to load at once (comma list of submit,status,download)")
    ap.add_argument("--backlog", type=int, default=-1,
                    help="jobs queued before the load starts, so workers stay busy even without the submit "
                         "load (default: 40 per worker per second of --duration)")
    ap.add_argument("--check", action="store_true",
                    help="exit 1 when status p99 is over --status-p99-ms (default: report only)")
    ap.add_argument("--json", help="write the results here")
    args = ap.parse_args()
    wrk = shutil.which("wrk")
    if not wrk:
        print("bench_load: wrk not found (apt-get install -y wrk); skipped", file=sys.stderr)
        return 2 if args.check else 0
    redis_server = shutil.which("redis-server") or "/usr/bin/redis-server"

    from worker.stub_policy import write_hold_policy

    tmp = Path(tempfile.mkdtemp(prefix="bench-load-"))
    procs: list[subprocess.Popen] = []
    rport, aport = free_port(), free_port()
    env = dict(os.environ, REDIS_URL=f"redis://127.0.0.1:{rport}/0", INTERSCENE_KEY_PREFIX="bench",
               INTERSCENE_STORAGE_DIR=str(tmp / "results"), INTERSCENE_CACHE_DIR=str(tmp / "cache"),
               INTERSCENE_MODELS_DIR=str(write_hold_policy(tmp / "models")), INTERSCENE_ACCESS_LOG="0",
               INTERSCENE_LOG_LEVEL="WARNING", INTERSCENE_BLOCK_MS="200", INTERSCENE_HEARTBEAT_S="0.5",
               OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1", PYTHONUNBUFFERED="1")
    cli = [sys.executable, "-m", "interscene.cli"]
    result: dict = {"duration_s": args.duration, "workers": args.workers, "connections": args.connections}
    try:
        procs.append(subprocess.Popen([redis_server, "--port", str(rport), "--bind", "127.0.0.1", "--save", "",
                                       "--appendonly", "no", "--dir", str(tmp)],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        wait_port(rport)
        for i in range(args.workers):
            procs.append(subprocess.Popen(cli + ["worker", "--name", f"bench-w{i}"], cwd=REPO, env=env,
                                          stdout=open(tmp / f"worker{i}.log", "wb"), stderr=subprocess.STDOUT))
        procs.append(subprocess.Popen(cli + ["serve", "--host", "127.0.0.1", "--port", str(aport)], cwd=REPO,
                                      env=env, stdout=open(tmp / "serve.log", "wb"), stderr=subprocess.STDOUT))
        wait_port(aport)
        base = f"http://127.0.0.1:{aport}"
        with httpx.Client(base_url=base, timeout=30) as c:
            job_id = c.post("/v1/jobs", json=JOB).json()["id"]
            deadline = time.monotonic() + 120
            while c.get(f"/v1/jobs/{job_id}").json()["status"] != "succeeded":
                if time.monotonic() > deadline:
                    raise RuntimeError("the warm-up job did not succeed; see " + str(tmp))
                time.sleep(0.2)
            backlog = args.backlog if args.backlog >= 0 else int(40 * args.workers * args.duration)
            body = json.dumps(JOB).encode()
            for _ in range(backlog):
                c.post("/v1/jobs", content=body, headers={"Content-Type": "application/json"})
            result["backlog"] = backlog
        (tmp / "submit.lua").write_text(WRK_SUBMIT % json.dumps(JOB))
        d = f"{max(1, int(round(args.duration)))}s"
        common = [wrk, "-t1", f"-c{args.connections}", f"-d{d}", "--latency", "--timeout", "5s"]
        runs = {
            "submit": common + ["-s", str(tmp / "submit.lua"), f"{base}/v1/jobs"],
            "status": common + [f"{base}/v1/jobs/{job_id}"],
            "download": common + [f"{base}/v1/jobs/{job_id}/clip?format=npz"],
        }
        wanted = [e.strip() for e in args.endpoints.split(",") if e.strip()]
        runs = {k: v for k, v in runs.items() if k in wanted}
        started = {k: subprocess.Popen(v, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
                   for k, v in runs.items()}
        # Workers saturated: sample the running count during the run.
        busy_samples = []
        from redis import Redis

        r = Redis.from_url(env["REDIS_URL"], decode_responses=True)
        t_end = time.monotonic() + args.duration
        while time.monotonic() < t_end:
            time.sleep(min(2.0, max(0.1, t_end - time.monotonic())))
            try:  # jobs running (delivered, not acknowledged) and jobs waiting (the group's lag)
                g = next(g for g in r.xinfo_groups("bench:stream") if g["name"] == "workers")
                busy_samples.append((int(g["pending"]), int(g.get("lag") or 0)))
            except Exception:
                busy_samples.append((None, None))
        for k, p in started.items():
            out, _ = p.communicate(timeout=args.duration + 60)
            result[k] = parse_wrk(out)
        try:
            stats = httpx.get(f"{base}/metrics", timeout=10).text
            m = re.search(r'interscene_jobs_finished_total\{status="succeeded"\} ([\d.e+]+)', stats)
            result["jobs_succeeded_during_run"] = int(float(m.group(1))) if m else None
        except Exception:
            pass
        result["pending_samples"] = busy_samples
        r.close()
    finally:
        for p in reversed(procs):
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        for p in reversed(procs):
            try:
                p.wait(15)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait(5)
        shutil.rmtree(tmp, ignore_errors=True)
    st = result.get("status", {})
    # Saturated: jobs were waiting for a worker at every sample (nobody idle for want of work).
    result["saturated"] = bool(result["pending_samples"]) and all(
        (lag or 0) > 0 for _p, lag in result["pending_samples"])
    result["responsive"] = st.get("p99_ms") is not None and st["p99_ms"] < args.status_p99_ms
    print(f"{'endpoint':10} {'req/s':>9} {'p50 ms':>8} {'p99 ms':>8} {'errors':>7}")
    for k in [k for k in ("submit", "status", "download") if k in result]:
        x = result[k]
        print(f"{k:10} {x['rps']:9.1f} {x['p50_ms'] or 0:8.2f} {x['p99_ms'] or 0:8.2f} {x['errors']:7d}")
    print(f"workers saturated: {result['saturated']} (running, waiting samples: {result['pending_samples'][:6]}...); "
          f"status p99 < {args.status_p99_ms:g} ms: {result['responsive']}")
    if args.json:
        Path(args.json).write_text(json.dumps(result, indent=2) + "\n")
    return 1 if args.check and not result["responsive"] else 0


if __name__ == "__main__":
    sys.exit(main())
