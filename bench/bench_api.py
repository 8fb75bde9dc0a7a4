"""Submit throughput and latency of the REST API on loopback, and status reads while
an MP4 renders.

Starts a throwaway redis-server and `interscene serve` (--api-workers processes),
then drives POST /v1/jobs with wrk (Debian package `wrk`; a Lua script makes the
POST): as fast as it goes, then paced at --rate twice: in step (every connection
pauses the same whole ms after each response, so all 20 send together) and jittered
(the same mean pause drawn per request, so they drift apart as independent clients
do). Targets (issue 25), checked on the jittered run: paced >= 2,000 submits/s with
p99 <= 10 ms. Then (unless --no-mp4) a worker synthesizes
one 30 s clip, and GET /v1/jobs/{id} is read paced at --status-rate, first alone,
then while the API converts that clip to MP4 (the first GET of clip?format=mp4);
target: status p99 <= 10 ms during the render.

    .venv/bin/python bench/bench_api.py [--duration 10] [--connections 8] [--rate 2000]
        [--api-workers 1] [--status-rate 200] [--no-mp4] [--strict]

--strict exits 1 when a target is missed (the default only reports, since the
numbers depend on what else the machine is doing).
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
import urllib.request
from pathlib import Path

from netwait import free_port, http_json, wait_http, wait_job, wait_port  # bench/netwait.py

REPO = Path(__file__).resolve().parents[1]
TARGET_RPS = 2000.0  # paced
TARGET_P99_MS = 10.0  # paced submits, and status reads while an MP4 renders

JOB = {
    "scene": {"version": 1,
              "objects": [{"id": "chair1", "kind": "chair", "pose": {"position": [2.0, 0.0, 0.0], "yaw_deg": 180}}],
              "character": {"position": [0.0, 0.0], "yaw_deg": 0}},
    "instruction": {"actions": [{"do": "walk_to", "position": [1.0, 0.0]}, {"do": "sit", "object": "chair1"}]},
    "options": {"seed": 0},
}
# The clip rendered to MP4 in the status-read run: a walk, then standing, 30 s in all.
MP4_JOB = {
    "scene": {"version": 1, "objects": [], "character": {"position": [0.0, 0.0], "yaw_deg": 0}},
    "instruction": {"actions": [{"do": "walk_to", "position": [2.5, 0.0]}, {"do": "idle", "seconds": 26.0}]},
    "options": {"seed": 0},
}


def to_ms(value: str) -> float:
    m = re.fullmatch(r"([\d.]+)(us|ms|s|m)", value.strip())
    if not m:
        raise ValueError(value)
    n, unit = float(m.group(1)), m.group(2)
    return n * {"us": 1e-3, "ms": 1.0, "s": 1e3, "m": 6e4}[unit]


def parse_wrk(out: str) -> dict:
    res = {"rps": float(re.search(r"Requests/sec:\s+([\d.]+)", out).group(1))}
    for pct in ("50", "75", "90", "99"):
        m = re.search(rf"^\s+{pct}%\s+(\S+)", out, re.M)
        if m:
            res[f"p{pct}_ms"] = to_ms(m.group(1))
    m = re.search(r"(\d+) requests in", out)
    res["requests"] = int(m.group(1)) if m else None
    m = re.search(r"Non-2xx or 3xx responses:\s+(\d+)", out)
    res["non_2xx"] = int(m.group(1)) if m else 0
    m = re.search(r"Socket errors:.*", out)
    res["socket_errors"] = m.group(0) if m else None
    return res


def lua_script(path: Path, delay_ms: float | None = None, post: bool = True, jitter: bool = False) -> Path:
    text = ('wrk.method = "POST"\n'
            f"wrk.body = {json.dumps(json.dumps(JOB))}\n"
            'wrk.headers["Content-Type"] = "application/json"\n') if post else ""
    if delay_ms and jitter:
        # The same mean pause drawn uniformly from whole ms around it: connections that
        # start together drift out of step, as independent clients are, instead of
        # sending all at once every pause (a burst of 20 queues ~5 ms behind itself).
        lo, hi = jitter_range(delay_ms)
        text += f"math.randomseed(1)\nfunction delay()\n  return math.random({lo}, {hi})\nend\n"
    elif delay_ms:
        # Each connection waits this long between requests: an open-ish load at a
        # fixed rate of about connections / (delay + latency).
        text += f"function delay()\n  return {delay_ms:.3f}\nend\n"
    path.write_text(text)
    return path


def jitter_range(delay_ms: float) -> tuple[int, int]:
    """Whole ms (wrk's unit) from lo to hi whose mean is `delay_ms` to the half ms."""
    lo = max(int(round(delay_ms * 0.2)), 0)
    return lo, max(int(round(2 * delay_ms - lo)), lo)


def cpu_seconds(pid: int) -> float:
    """User + system CPU time of a process (Linux /proc)."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return float("nan")


def tree_cpu_seconds(pid: int) -> float:
    """CPU seconds of a process and its children (uvicorn's worker processes)."""
    total = cpu_seconds(pid)
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            if int(stat.read_text().rsplit(")", 1)[1].split()[1]) == pid:
                total += cpu_seconds(int(stat.parent.name))
        except (OSError, IndexError, ValueError):
            pass
    return total


def paced_delay_ms(connections: int, rate: float, latency_ms: float = 1.5) -> float:
    """wrk's per-connection pause for about `rate` requests/s, less `latency_ms`, what
    a request takes (~1.5 ms on an idle loopback; the paced run measures it)."""
    return max(connections / rate * 1000.0 - latency_ms, 0.0)


def synthesize_mp4_job(base: str, env: dict, tmp: Path) -> str:
    """The 30 s clip of the status-read run, made by `interscene worker --max-jobs 1`
    while the queue holds nothing else."""
    worker = subprocess.Popen([sys.executable, "-m", "interscene.cli", "worker", "--max-jobs", "1"], cwd=REPO,
                              env=env, stdout=open(tmp / "worker.log", "wb"), stderr=subprocess.STDOUT)
    try:
        job_id = http_json("POST", base + "/v1/jobs", MP4_JOB, timeout=10)["id"]
        wait_job(base, job_id, why=lambda: (tmp / "worker.log").read_text()[-2000:])
    finally:
        if worker.poll() is None:
            worker.terminate()
        worker.wait(30)
    return job_id


def status_during_mp4(base: str, job_id: str, tmp: Path, duration: int, rate: float, threads: int) -> dict:
    """Status reads paced at `rate`, alone and while the API renders the clip of
    `job_id` to MP4 (its first GET of clip?format=mp4)."""
    import threading
    import time

    conns = 4
    lua = lua_script(tmp / "status.lua", delay_ms=paced_delay_ms(conns, rate), post=False)
    url = f"{base}/v1/jobs/{job_id}"
    # The 30 s clip renders in 3-4 s on a 2-core machine (session 26; ~10 s before the
    # MP4 work): 2 s of reads fit inside it.
    alone = run_wrk(url, lua, min(duration, 2), conns, threads)
    render: dict = {}

    def fetch_mp4():
        t0 = time.perf_counter()
        with urllib.request.urlopen(f"{url}/clip?format=mp4", timeout=600) as r:
            render["bytes"] = len(r.read())
        render["seconds"] = time.perf_counter() - t0

    fetch = threading.Thread(target=fetch_mp4)
    t0 = time.perf_counter()
    fetch.start()
    time.sleep(0.3)  # the conversion has started
    during = run_wrk(url, lua, min(duration, 2), conns, threads)
    wrk_end = time.perf_counter() - t0
    fetch.join()
    during["covered"] = render.get("seconds", 0.0) >= wrk_end  # the render lasted the whole wrk run
    return {"alone": alone, "during": during, "render": render}


def server_side(metrics: str) -> dict:
    """In-process latency of POST /v1/jobs from the API's own histogram (all runs,
    warm-up included): share of requests within 5 and 25 ms."""
    buckets = {}
    for le, n in re.findall(r'interscene_http_request_duration_seconds_bucket\{le="([^"]+)",method="POST",'
                            r'route="/v1/jobs",status="202"\} ([\d.e+]+)', metrics):
        buckets[le] = float(n)
    total = buckets.get("+Inf", 0.0)
    if not total:
        return {}
    return {"count": int(total), "le_5ms": buckets.get("0.005", 0) / total, "le_25ms": buckets.get("0.025", 0) / total}


def run_wrk(url: str, lua: Path, duration: int, connections: int, threads: int) -> dict:
    cmd = ["wrk", f"-t{threads}", f"-c{connections}", f"-d{duration}s", "--latency", "-s", str(lua), url]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    res = parse_wrk(out)
    res["raw"] = out
    return res


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=int, default=10)
    ap.add_argument("--connections", type=int, default=8)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--access-log", action="store_true", help="keep uvicorn's access log on")
    ap.add_argument("--rate", type=float, default=TARGET_RPS, help="submits/s of the paced run")
    ap.add_argument("--api-workers", type=int, default=1, help="INTERSCENE_API_WORKERS of the server")
    ap.add_argument("--status-rate", type=float, default=200.0, help="status reads/s of the MP4 run")
    ap.add_argument("--no-mp4", action="store_true", help="skip the status reads during an MP4 render")
    ap.add_argument("--strict", action="store_true")
    args = ap.parse_args(argv)

    if not shutil.which("wrk"):
        print("bench_api: wrk not found (apt-get install -y wrk); skipped")
        return 0
    redis_server = shutil.which("redis-server")
    if not redis_server:
        print("bench_api: redis-server not found; skipped")
        return 0

    tmp = Path(tempfile.mkdtemp(prefix="bench-api-"))
    rport, aport = free_port(), free_port()
    procs: list[subprocess.Popen] = []
    try:
        procs.append(subprocess.Popen(
            [redis_server, "--port", str(rport), "--bind", "127.0.0.1", "--save", "", "--appendonly", "no",
             "--dir", str(tmp)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        wait_port(rport)
        env = dict(os.environ, REDIS_URL=f"redis://127.0.0.1:{rport}/0",
                   INTERSCENE_STORAGE_DIR=str(tmp / "results"), INTERSCENE_LOG_LEVEL="WARNING",
                   INTERSCENE_ACCESS_LOG="1" if args.access_log else "0",
                   INTERSCENE_API_WORKERS=str(args.api_workers),
                   # The runs queue more jobs than one client's default quotas allow
                   # (100,000 queued, 1,000,000 simulated seconds a day: ~90,900 jobs).
                   INTERSCENE_QUOTA_MAX_QUEUED="0", INTERSCENE_QUOTA_SIM_SECONDS_PER_DAY="0")
        env.pop("INTERSCENE_API_KEYS", None)
        log = open(tmp / "serve.log", "wb")
        procs.append(subprocess.Popen([sys.executable, "-m", "interscene.cli", "serve", "--host", "127.0.0.1",
                                       "--port", str(aport)], cwd=REPO, env=env, stdout=log,
                                      stderr=subprocess.STDOUT))
        base = f"http://127.0.0.1:{aport}"
        wait_http(base + "/readyz")

        mp4_job = None if args.no_mp4 else synthesize_mp4_job(base, env, tmp)
        lua = lua_script(tmp / "post.lua")
        run_wrk(base + "/v1/jobs", lua, 2, args.connections, args.threads)  # warm-up
        # 1. saturation: as fast as the server goes with N connections
        api_pid, redis_pid = procs[1].pid, procs[0].pid
        cpu0 = tree_cpu_seconds(api_pid), cpu_seconds(redis_pid)
        res = run_wrk(base + "/v1/jobs", lua, args.duration, args.connections, args.threads)
        cpu1 = tree_cpu_seconds(api_pid), cpu_seconds(redis_pid)
        res["api_cpu_ms"] = (cpu1[0] - cpu0[0]) * 1000.0 / max(res["requests"] or 1, 1)
        res["redis_cpu_ms"] = (cpu1[1] - cpu0[1]) * 1000.0 / max(res["requests"] or 1, 1)
        # 2. paced at about the target rate: latency where the service should run.
        # wrk paces each connection by a pause after each response, in whole ms, so
        # the rate is connections / (pause + latency): 20 connections make a 1 ms step
        # about 10 % of the rate, and a 3 s run measures the latency the pause allows for.
        conns = 20
        probe = run_wrk(base + "/v1/jobs", lua_script(tmp / "probe.lua", delay_ms=paced_delay_ms(conns, args.rate)),
                        3, conns, args.threads)
        pause = float(round(paced_delay_ms(conns, args.rate, probe.get("p50_ms", 1.5))))
        paced_lua = lua_script(tmp / "paced.lua", delay_ms=pause)
        paced = run_wrk(base + "/v1/jobs", paced_lua, args.duration, conns, args.threads)
        paced["pause_ms"] = pause
        # Jittered pauses (see lua_script), what the target is checked on; out of step the
        # requests wait less, so the pause for the rate is measured again.
        probe = run_wrk(base + "/v1/jobs", lua_script(tmp / "jprobe.lua", delay_ms=pause, jitter=True),
                        3, conns, args.threads)
        # Aimed 5 % over the rate, so that the half-ms steps of the pause land at or above it.
        jpause = paced_delay_ms(conns, 1.05 * args.rate, probe.get("p50_ms", 1.5))
        jittered = run_wrk(base + "/v1/jobs", lua_script(tmp / "jittered.lua", delay_ms=jpause, jitter=True),
                           args.duration, conns, args.threads)
        jittered["pause_ms"] = sum(jitter_range(jpause)) / 2
        mp4 = None if mp4_job is None else status_during_mp4(base, mp4_job, tmp, args.duration,
                                                              args.status_rate, args.threads)

        with urllib.request.urlopen(base + "/metrics", timeout=5) as r:
            metrics = r.read().decode()
        m = re.search(r"^interscene_jobs_submitted_total ([\d.e+]+)$", metrics, re.M)
        stored = int(float(m.group(1))) if m else -1
        server = server_side(metrics)
    finally:
        for p in reversed(procs):
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
                try:
                    p.wait(10)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()
        shutil.rmtree(tmp, ignore_errors=True)

    nan = float("nan")
    ok_rate = jittered["rps"] >= TARGET_RPS
    ok_p99 = jittered.get("p99_ms", 1e9) <= TARGET_P99_MS
    expected = res["requests"] + paced["requests"] + jittered["requests"]
    print(f"bench_api: POST /v1/jobs on loopback, {args.duration} s per run, access log "
          f"{'on' if args.access_log else 'off'}, {args.api_workers} API worker(s), {os.cpu_count()} CPUs, "
          f"load average {os.getloadavg()[0]:.2f}")
    print(f"  saturation ({args.connections} connections): {res['rps']:8.1f} submits/s; "
          f"p50 {res.get('p50_ms', nan):.2f} ms, p90 {res.get('p90_ms', nan):.2f} ms, p99 {res.get('p99_ms', nan):.2f} ms")
    print(f"  paced in step ({conns} connections, ~{args.rate:.0f}/s, pause {paced['pause_ms']:.2f} ms, "
          f"all connections sending together): {paced['rps']:8.1f} submits/s; "
          f"p50 {paced.get('p50_ms', nan):.2f} ms, p90 {paced.get('p90_ms', nan):.2f} ms, "
          f"p99 {paced.get('p99_ms', nan):.2f} ms")
    print(f"  paced ({conns} connections, ~{args.rate:.0f}/s, pause {jittered['pause_ms']:.2f} ms on average, "
          f"jittered): {jittered['rps']:8.1f} submits/s "
          f"(target >= {TARGET_RPS:.0f}) {'OK' if ok_rate else 'MISSED'}; "
          f"p50 {jittered.get('p50_ms', nan):.2f} ms, p90 {jittered.get('p90_ms', nan):.2f} ms, "
          f"p99 {jittered.get('p99_ms', nan):.2f} ms  (target <= {TARGET_P99_MS:.0f} ms) {'OK' if ok_p99 else 'MISSED'}")
    print(f"  CPU per submit (saturation run, contention-independent): API processes {res['api_cpu_ms']:.3f} ms, "
          f"redis-server {res['redis_cpu_ms']:.3f} ms  (=> ~{1000.0 / res['api_cpu_ms']:.0f} submits/s per API core)")
    if server:
        print(f"  server-side (API histogram, {server['count']} submits): {server['le_5ms'] * 100:.2f}% within 5 ms, "
              f"{server['le_25ms'] * 100:.2f}% within 25 ms")
    print(f"  non-2xx {res['non_2xx'] + paced['non_2xx'] + jittered['non_2xx']}, jobs in Redis {stored} "
          f"(>= {expected} measured + warm-up)")
    ok_mp4 = True
    if mp4:
        a, d, r = mp4["alone"], mp4["during"], mp4["render"]
        ok_mp4 = d.get("p99_ms", 1e9) <= TARGET_P99_MS and d["covered"] and d["non_2xx"] == 0
        print(f"  status reads (GET /v1/jobs/{{id}}, ~{args.status_rate:.0f}/s): alone p50 {a.get('p50_ms', nan):.2f} ms, "
              f"p99 {a.get('p99_ms', nan):.2f} ms; while a 30 s clip renders to MP4 ({r.get('seconds', nan):.1f} s, "
              f"{r.get('bytes', 0) / 1e6:.1f} MB{'' if d['covered'] else ', ended before the reads did'}): "
              f"{d['rps']:.0f}/s, p50 {d.get('p50_ms', nan):.2f} ms, p99 {d.get('p99_ms', nan):.2f} ms "
              f"(target <= {TARGET_P99_MS:.0f} ms) {'OK' if ok_mp4 else 'MISSED'}")
    for r in (res, paced, jittered) + ((mp4["alone"], mp4["during"]) if mp4 else ()):
        if r["socket_errors"]:
            print(f"  {r['socket_errors']}")
    if args.strict and not (ok_rate and ok_p99 and ok_mp4 and res["non_2xx"] == 0 and paced["non_2xx"] == 0
                            and jittered["non_2xx"] == 0):
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
