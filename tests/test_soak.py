"""Soak: one worker runs many short idle jobs in a row (stand-in hold policy). Its
resident memory (VmRSS of /proc/PID/status) after the warm-up must grow < 10 %, its
open file descriptors (/proc/PID/fd) must not creep, and no temporary files are
left behind (the worker's TMPDIR and the storage's .tmp- files).

    make test       100 jobs, warm-up 50   (soak_short)
    make test-slow  500 jobs, warm-up 50   (soak_long)
"""
from __future__ import annotations

import json
import os
import time
from pathlib import Path

import pytest

from pipeline_stack import hold_models, job_body, start_stack  # noqa: F401  (fixture)

IDLE = {"actions": [{"do": "idle", "seconds": 0.5}]}


def _rss_kb(pid: int) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    raise RuntimeError("no VmRSS")


def _fds(pid: int) -> int:
    return len(os.listdir(f"/proc/{pid}/fd"))


def run_soak(redis_url: str, tmp: Path, models: Path, n_jobs: int, warmup: int, deadline_s: float) -> dict:
    wtmp = tmp / "worker-tmp"
    wtmp.mkdir()
    with start_stack(redis_url, tmp, models, workers=1,
                     worker_env={"TMPDIR": str(wtmp), "INTERSCENE_WEBHOOKS_IN_WORKER": "0"}) as st:
        w = st.workers[0]
        with st.http(timeout=30) as c:
            ids = []
            for i in range(n_jobs):  # idempotency key per job: distinct bodies not needed
                r = c.post("/v1/jobs", json=job_body(IDLE), headers={"Idempotency-Key": f"soak-{i}"})
                assert r.status_code == 202, r.text
                ids.append(r.json()["id"])
            samples = []  # (jobs done, rss kB, fds)
            t0 = time.monotonic()
            done = 0
            tmp_at_warmup = None  # files a library writes once per process (e.g. a .ses id) are not leaks
            from services.queue import JobQueue

            q = JobQueue()
            try:
                while time.monotonic() - t0 < deadline_s:
                    assert w.poll() is None, f"worker exited rc={w.returncode}\n{st.procs.logs()}"
                    pipe = q.r.pipeline(transaction=False)
                    for j in ids:
                        pipe.hget(q.job_key(j), "status")
                    done = sum(1 for s in pipe.execute() if s in ("succeeded", "failed", "canceled"))
                    samples.append((done, _rss_kb(w.pid), _fds(w.pid)))
                    if tmp_at_warmup is None and done >= warmup:
                        tmp_at_warmup = {str(p) for p in wtmp.rglob("*")}
                    if done >= n_jobs:
                        break
                    time.sleep(0.5)
                elapsed = time.monotonic() - t0
                statuses = [q.get_raw(j).get("status") for j in ids]
            finally:
                q.close()
            time.sleep(0.5)
            final = (done, _rss_kb(w.pid), _fds(w.pid))
        base = next((s for s in samples if s[0] >= warmup), samples[-1])
        first = samples[0]
        leftovers = sorted({str(p) for p in wtmp.rglob("*")} - (tmp_at_warmup or set()))
        leftovers += [str(p) for p in Path(st.env["INTERSCENE_STORAGE_DIR"]).rglob(".tmp-*")]
        out = {
            "jobs": n_jobs, "elapsed_s": round(elapsed, 1), "jobs_per_s": round(n_jobs / elapsed, 2),
            "succeeded": statuses.count("succeeded"),
            "rss_first_mb": round(first[1] / 1024, 1), "rss_after_warmup_mb": round(base[1] / 1024, 1),
            "rss_final_mb": round(final[1] / 1024, 1),
            "rss_growth_pct": round(100.0 * (final[1] - base[1]) / base[1], 2),
            "rss_max_mb": round(max(s[1] for s in samples) / 1024, 1),
            "fds_after_warmup": base[2], "fds_final": final[2], "fds_max": max(s[2] for s in samples),
            "tmp_leftovers": leftovers[:10], "tmp_per_process": sorted(tmp_at_warmup or [])[:5],
        }
        print("SOAK", json.dumps(out))
        assert out["succeeded"] == n_jobs, (out, st.procs.logs())
        assert out["rss_growth_pct"] < 10.0, out
        assert out["fds_final"] <= out["fds_after_warmup"] + 2 and out["fds_max"] <= out["fds_after_warmup"] + 8, out
        assert not leftovers, out
        return out


def test_soak_short(redis_url, tmp_path, hold_models):
    run_soak(redis_url, tmp_path, hold_models, int(os.environ.get("SOAK_JOBS", "100")), warmup=50,
             deadline_s=240)


@pytest.mark.slow
def test_soak_long(redis_url, tmp_path, hold_models):
    run_soak(redis_url, tmp_path, hold_models, 500, warmup=50, deadline_s=1200)
