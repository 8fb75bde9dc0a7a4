"""Fault injection with real processes: 3 workers running short idle jobs (the
stand-in hold policy) while a chaos loop SIGKILLs a random worker every few seconds
and starts a replacement, and the test's own Redis (append-only file, fsync on
every write) is SIGKILLed once mid-run and restarted on the same port.

Checked: every job ends `succeeded`, exactly one stored result per job, exactly one
webhook delivery per job (receiver on loopback), all within a bounded time.
Measured (printed, and in docs/reliability.md): jobs lost, duplicates, worst
recovery after a kill (kill -> the victim's job running again on another worker),
Redis outage length and what the API/workers did during it.

    make test       FAULT_JOBS=40  (fault_small)
    make test-slow  200 jobs       (fault_large)
"""
from __future__ import annotations

import json
import os
import random
import signal
import subprocess
import threading
import time
from pathlib import Path

import httpx
import pytest
import redis

from conftest import REDIS_SERVER, _wait_port, free_port, stop_process
from pipeline_stack import Receiver, hold_models, job_body, start_stack  # noqa: F401  (fixture)

IDLE_SHORT = {"actions": [{"do": "idle", "seconds": float(os.environ.get("FAULT_IDLE_S", "10"))}]}


class AofRedis:
    """A redis-server with appendonly yes / appendfsync always that can be killed
    and restarted on the same port with the same data directory."""

    def __init__(self, d: Path):
        self.dir = d
        self.port = free_port()
        self.proc: subprocess.Popen | None = None
        self.url = f"redis://127.0.0.1:{self.port}/0"

    def start(self) -> None:
        log = open(self.dir / "redis.log", "ab")
        self.proc = subprocess.Popen(
            [REDIS_SERVER, "--port", str(self.port), "--bind", "127.0.0.1", "--save", "",
             "--appendonly", "yes", "--appendfsync", "always", "--dir", str(self.dir)],
            stdout=log, stderr=subprocess.STDOUT)
        _wait_port(self.port, self.proc, 10.0, "redis-server")
        # Port open is not "loaded": wait until it answers commands (AOF replayed).
        deadline = time.monotonic() + 20
        c = redis.Redis.from_url(self.url, socket_timeout=1)
        while True:
            try:
                c.ping()
                break
            except redis.BusyLoadingError:
                if time.monotonic() > deadline:
                    raise
                time.sleep(0.05)
        c.close()

    def kill(self) -> None:
        assert self.proc is not None
        self.proc.send_signal(signal.SIGKILL)
        self.proc.wait(10)

    def stop(self) -> None:
        if self.proc is not None:
            stop_process(self.proc, signal.SIGTERM, 5)


def _raw(r: redis.Redis, prefix: str, ids: list[str]) -> dict[str, dict]:
    """Job records straight from Redis ({} while Redis is down)."""
    from services.queue import JobQueue  # key layout lives there

    try:
        pipe = r.pipeline(transaction=False)
        for j in ids:
            pipe.hgetall(f"{prefix}:job:{j}")
        return dict(zip(ids, pipe.execute()))
    except redis.RedisError:
        return {}


def run_fault(tmp: Path, models: Path, n_jobs: int, deadline_s: float, kill_every_s: float = 2.0,
              n_workers: int = 3) -> dict:
    rdir = tmp / "redis"
    rdir.mkdir()
    rs = AofRedis(rdir)
    rs.start()
    rng = random.Random(1234)
    out: dict = {"jobs": n_jobs}
    try:
        with Receiver() as recv, start_stack(rs.url, tmp, models, workers=n_workers,
                                             worker_env={"INTERSCENE_MAX_ATTEMPTS": "10",
                                                         "INTERSCENE_WEBHOOK_LEASE_S": "5",
                                                         "INTERSCENE_WEBHOOK_BACKOFF_S": "0.5"},
                                             # in the base env too: replacement workers get it
                                             env={"INTERSCENE_MAX_ATTEMPTS": "10",
                                                  "INTERSCENE_WEBHOOK_LEASE_S": "5",
                                                  "INTERSCENE_WEBHOOK_BACKOFF_S": "0.5"}) as st:
            prefix = st.env["INTERSCENE_KEY_PREFIX"]
            # Check the key layout guess once, so the raw reads below are not silently empty.
            from services.queue import JobQueue
            q = JobQueue()
            assert q.job_key("x" * 24) == f"{prefix}:job:{'x' * 24}", q.job_key("x" * 24)
            q.close()
            r = redis.Redis.from_url(rs.url, decode_responses=True, socket_timeout=2,
                                     socket_connect_timeout=1)
            names = {f"w{i + 1}": w for i, w in enumerate(st.workers)}
            gen = {k: 1 for k in names}
            ids: list[str] = []
            submit_errors: list[str] = []
            lock = threading.Lock()
            stop = threading.Event()
            t0 = time.monotonic()
            events: list[str] = []

            def submitter():
                with st.http(timeout=10) as c:
                    for i in range(n_jobs):
                        body = job_body(IDLE_SHORT, callback_url=recv.url(f"/hook/{i}"))
                        for attempt in range(200):  # retried with the same Idempotency-Key
                            if stop.is_set():
                                return
                            try:
                                resp = c.post("/v1/jobs", json=body, headers={"Idempotency-Key": f"fault-{i}"})
                                if resp.status_code == 202:
                                    with lock:
                                        ids.append(resp.json()["id"])
                                    break
                                submit_errors.append(f"{i}: {resp.status_code}")
                            except httpx.HTTPError as exc:
                                submit_errors.append(f"{i}: {type(exc).__name__}")
                            time.sleep(0.25)
                        else:
                            return
                        time.sleep(0.02)

            sub = threading.Thread(target=submitter, daemon=True)
            sub.start()

            kills: list[dict] = []  # {victim, job, t_kill, t_recovered}
            unexpected_exits: list[str] = []
            redis_restart: dict = {}
            next_kill = time.monotonic() + kill_every_s
            kill_milestones = [n_jobs // 6, n_jobs // 2, (5 * n_jobs) // 6]
            done_ids: set[str] = set()
            while True:
                now = time.monotonic()
                if now - t0 > deadline_s:
                    break
                with lock:
                    known = list(ids)
                recs = _raw(r, prefix, known)
                if recs:
                    done_ids = {j for j, h in recs.items() if h.get("status") in ("succeeded", "failed", "canceled")}
                    for k in kills:
                        if k["t_recovered"] is None and k["job"]:
                            h = recs.get(k["job"], {})
                            if h.get("status") == "running" and h.get("worker") != k["victim"]:
                                k["t_recovered"], k["rescuer"] = now, h.get("worker")
                            elif h.get("status") in ("succeeded", "failed", "canceled"):
                                k["t_recovered"] = now
                if len(known) == n_jobs and len(done_ids) == n_jobs:
                    break
                # Redis: killed once, when about a third of the jobs are done.
                if not redis_restart and len(done_ids) >= n_jobs // 3:
                    tk = time.monotonic()
                    rs.kill()
                    time.sleep(1.0)
                    rs.start()
                    redis_restart = {"down_s": round(time.monotonic() - tk, 2), "at_done": len(done_ids)}
                    events.append(f"{tk - t0:.1f}s redis SIGKILL+restart")
                # Workers that exited without being killed (e.g. on the Redis outage): note, replace.
                for name, w in list(names.items()):
                    if w.poll() is not None:
                        unexpected_exits.append(f"{name} rc={w.returncode}")
                        del names[name]
                        base = name.split(".")[0]
                        gen[base] += 1
                        nn = f"{base}.{gen[base]}"
                        names[nn] = st.worker(nn)
                # Kills on a clock, and also at progress milestones, so a fast machine that
                # drains the queue within a few kill periods still sees at least three kills.
                milestone = bool(kill_milestones) and len(done_ids) >= kill_milestones[0]
                if (now >= next_kill or milestone) and len(done_ids) < n_jobs:
                    next_kill = now + kill_every_s
                    if milestone:
                        kill_milestones.pop(0)
                    busy = sorted({h.get("worker") for h in recs.values()
                                   if h.get("status") == "running" and h.get("worker") in names})
                    # A milestone kill takes a worker that is mid-job (the case recovery is
                    # about); a clock kill takes any worker, busy or starting up.
                    victim = rng.choice(busy) if (milestone and busy) else rng.choice(sorted(names))
                    running = [j for j, h in recs.items() if h.get("status") == "running" and h.get("worker") == victim]
                    w = names.pop(victim)
                    w.send_signal(signal.SIGKILL)
                    w.wait(10)
                    tk = time.monotonic()
                    kills.append({"victim": victim, "job": running[0] if running else None, "t_kill": tk,
                                  "t_recovered": None, "rescuer": None})
                    events.append(f"{tk - t0:.1f}s kill {victim} (job {running[0][:8] if running else '-'})")
                    base = victim.split(".")[0]
                    gen[base] += 1
                    nn = f"{base}.{gen[base]}"
                    names[nn] = st.worker(nn)
                time.sleep(0.1)
            stop.set()
            sub.join(15)
            elapsed = time.monotonic() - t0

            # Webhooks are sent after the job finishes: give the senders a moment.
            wh_deadline = time.monotonic() + 30
            while time.monotonic() < wh_deadline:
                if len({h.path for h in recv.hits}) >= n_jobs:
                    break
                time.sleep(0.2)
            time.sleep(1.0)  # a late duplicate would show here

            recs = _raw(r, prefix, ids)
            from services.storage import LocalStorage

            storage = LocalStorage(st.env["INTERSCENE_STORAGE_DIR"])
            statuses = {j: recs.get(j, {}).get("status") for j in ids}
            lost = [j for j, s in statuses.items() if s != "succeeded"]
            dup_results, missing_results = [], []
            for j in ids:
                files = storage.list(j)
                prefixes = {f.split("/")[0] for f in files}
                if len(prefixes) > 1:
                    dup_results.append((j, files))
                elif not prefixes and statuses[j] == "succeeded":
                    missing_results.append(j)
            by_path: dict[str, int] = {}
            for h in recv.hits:
                by_path[h.path] = by_path.get(h.path, 0) + 1
            wh_dupes = {p: n for p, n in by_path.items() if n > 1}
            # What a receiver using the client's WebhookInbox sees: each job once.
            from interscene.client import WebhookInbox

            inbox = WebhookInbox()
            seen_jobs: list[str] = []
            for h in sorted(recv.hits, key=lambda h: h.at):
                rec = inbox.accept(h.headers, h.body)
                if rec is not None:
                    seen_jobs.append(rec["id"])
            user_dupes = len(seen_jobs) - len(set(seen_jobs))
            wh_missing = n_jobs - len(by_path)
            missing_detail = {}
            for i, j in enumerate(ids):
                if f"/hook/{i}" not in by_path and len(missing_detail) < 5:
                    try:
                        missing_detail[j] = {"delivery": r.hgetall(f"{prefix}:webhook:job:{j}"),
                                             "due": r.zscore(f"{prefix}:webhooks", f"job:{j}"), "now": time.time(),
                                             "job": {k: v for k, v in recs.get(j, {}).items()
                                                     if k in ("status", "attempts", "worker", "callback_url")}}
                    except redis.RedisError as exc:
                        missing_detail[j] = str(exc)
            recov = [k["t_recovered"] - k["t_kill"] for k in kills if k["job"] and k["t_recovered"]]
            unrecovered = [k for k in kills if k["job"] and not k["t_recovered"]]
            attempts = [int(recs.get(j, {}).get("attempts") or 0) for j in ids]
            # The job ids of two submits with one Idempotency-Key are one job.
            out.update({
                "submitted": len(ids), "distinct_ids": len(set(ids)), "elapsed_s": round(elapsed, 1),
                "lost": len(lost) + (n_jobs - len(ids)), "not_succeeded": {j: statuses[j] for j in lost},
                "duplicate_results": len(dup_results), "duplicate_detail": dup_results[:5],
                "missing_results": len(missing_results), "missing_results_detail": missing_results[:5],
                "webhook_duplicates": len(wh_dupes), "webhook_reposts": sum(n - 1 for n in wh_dupes.values()),
                "webhook_duplicates_after_inbox": user_dupes, "webhook_jobs_after_inbox": len(set(seen_jobs)),
                "webhook_dup_detail": {
                    p: [(h.headers.get("x-interscene-attempt"), json.loads(h.body).get("attempts"),
                         json.loads(h.body).get("status")) for h in recv.hits if h.path == p]
                    for p in list(wh_dupes)[:5]},
                "webhook_dup_delivery_ids": {p: [h.headers.get("x-interscene-delivery") for h in recv.hits
                                                 if h.path == p] for p in wh_dupes},
                "webhook_missing": wh_missing, "webhook_missing_detail": missing_detail, "kills": len(kills),
                "kills_mid_job": sum(1 for k in kills if k["job"]),
                "worst_recovery_s": round(max(recov), 2) if recov else None,
                "mean_recovery_s": round(sum(recov) / len(recov), 2) if recov else None,
                "unrecovered": len(unrecovered), "redis_restart": redis_restart,
                "unexpected_worker_exits": unexpected_exits, "submit_retries": len(submit_errors),
                "max_attempts_seen": max(attempts) if attempts else 0, "events": events,
            })
            r.close()
            print("FAULT", json.dumps({k: v for k, v in out.items() if k != "events"}))
            if out["lost"] or dup_results or wh_dupes or wh_missing or unrecovered:
                out["logs"] = st.procs.logs()
            return out
    finally:
        rs.stop()


def _check(res: dict, n: int) -> None:
    msg = json.dumps({k: v for k, v in res.items() if k != "logs"}, indent=1)[:6000] + "\n" + res.get("logs", "")[-8000:]
    assert res["submitted"] == n and res["distinct_ids"] == n, msg
    assert res["lost"] == 0, msg
    assert res["duplicate_results"] == 0, msg
    assert res["missing_results"] == 0, msg  # succeeded, but its files were deleted
    # Webhooks are at-least-once by design (services/webhooks.py): a worker SIGKILLed
    # after its POST but before recording it (a window the Redis outage widens: the
    # outcome waits for Redis) leads to a repost when the lease runs out. Such a
    # repost must carry the same X-Interscene-Delivery id, so receivers can dedupe.
    assert res["webhook_missing"] == 0, msg
    assert res["webhook_duplicates"] <= res["kills"], msg
    assert all(len(set(ids)) == 1 for ids in res["webhook_dup_delivery_ids"].values()), msg
    # ... and a receiver deduplicating on it (interscene.client.WebhookInbox) sees
    # every job exactly once.
    assert res["webhook_duplicates_after_inbox"] == 0 and res["webhook_jobs_after_inbox"] == n, msg
    assert res["unrecovered"] == 0, msg
    assert res["redis_restart"], msg  # the restart happened mid-run
    assert res["kills"] >= 3 and res["kills_mid_job"] >= 1, msg


def test_fault_small(tmp_path, hold_models):
    n = int(os.environ.get("FAULT_JOBS", "40"))
    res = run_fault(tmp_path, hold_models, n, deadline_s=float(os.environ.get("FAULT_DEADLINE_S", "150")))
    _check(res, n)


@pytest.mark.slow
def test_fault_large(tmp_path, hold_models):
    res = run_fault(tmp_path, hold_models, 200, deadline_s=600)
    _check(res, 200)
