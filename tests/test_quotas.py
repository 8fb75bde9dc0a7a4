"""Quotas per API key on a real Redis with real workers: queued-jobs limit under
concurrent submits (429 + Retry-After, never over the limit), simulated seconds per
day reserved at submit and reconciled with what the jobs simulated, refunds for
canceled jobs, the running-jobs limit, and GET /v1/usage."""
from __future__ import annotations

import json
import threading

import pytest

from pipeline_stack import IDLE, hold_models, job_body, start_stack  # noqa: F401

KQ, KD, KR, KF = "key-queued-1", "key-day-22", "key-running-333", "key-free-4444"
QUOTAS = {KQ: {"max_queued": 5}, KD: {"sim_seconds_per_day": 10}, KR: {"max_running": 1}}


@pytest.fixture(scope="module")
def stack(redis_url, tmp_path_factory, hold_models):  # noqa: F811
    env = {"INTERSCENE_API_KEYS": ",".join([KQ, KD, KR, KF]), "INTERSCENE_QUOTAS": json.dumps(QUOTAS),
           "INTERSCENE_QUOTA_RETRY_AFTER_S": "7"}
    # No workers at first: the first test needs its jobs to stay queued.
    with start_stack(redis_url, tmp_path_factory.mktemp("quotas"), hold_models, env=env, workers=0) as s:
        yield s


def ensure_workers(stack, n: int) -> None:
    while len(stack.workers) < n:
        stack.worker(f"w{len(stack.workers) + 1}")


def test_queued_limit_holds_under_concurrent_submits(stack):
    results: list = []
    start = threading.Barrier(16)

    def submit(i):
        with stack.http(KQ) as c:
            start.wait()
            r = c.post("/v1/jobs", json=job_body(options={"seed": i}))
            results.append((r.status_code, r.headers.get("retry-after"), r.json()))

    threads = [threading.Thread(target=submit, args=(i,)) for i in range(16)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(30)
    codes = sorted(code for code, _, _ in results)
    assert codes == [202] * 5 + [429] * 11, codes
    for code, retry_after, body in results:
        if code == 429:
            assert retry_after == "7" and body["limit"] == "max_queued" and body["allowed"] == 5
            assert body["retry_after_s"] == 7 and "quota" in body["detail"]
    with stack.http(KQ) as c:
        u = c.get("/v1/usage").json()
        assert u["queued"] == 5 and u["running"] == 0 and u["limits"]["max_queued"] == 5
        assert c.post("/v1/batches", json={"scene": job_body()["scene"], "instruction": IDLE,
                                           "seeds": [1, 2]}).status_code == 429
        r = c.post("/v1/batches", json={"scene": job_body()["scene"], "instruction": IDLE, "seeds": list(range(6))})
        assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["seeds"]  # could never fit
        first = next(b["id"] for code, _, b in results if code == 202)
        assert c.delete(f"/v1/jobs/{first}").status_code == 200
        assert c.get("/v1/usage").json()["queued"] == 4
        assert c.post("/v1/jobs", json=job_body()).status_code == 202
    with stack.http(KF) as c:  # other keys are not affected
        assert c.post("/v1/jobs", json=job_body()).status_code == 202
        assert c.get("/v1/usage").json()["queued"] == 1


def test_canceled_queued_job_gives_its_seconds_back(stack):
    with stack.http(KD) as c:
        before = c.get("/v1/usage").json()["sim_seconds_today"]
        job_id = c.post("/v1/jobs", json=job_body(options={"max_seconds": 4.0})).json()["id"]
        assert c.get("/v1/usage").json()["sim_seconds_today"] == pytest.approx(before + 4.0)
        assert c.delete(f"/v1/jobs/{job_id}").status_code == 200  # no worker yet: canceled at once
        assert c.get("/v1/usage").json()["sim_seconds_today"] == pytest.approx(before)
    ensure_workers(stack, 2)  # for the next tests; they boot meanwhile


def test_sim_seconds_per_day_reserved_then_reconciled(stack):
    from services.quotas import seconds_to_next_day

    with stack.http(KD) as c:
        assert c.get("/v1/usage").json()["sim_seconds_today"] == 0
        a = c.post("/v1/jobs", json=job_body(options={"max_seconds": 4.0})).json()["id"]
        b = c.post("/v1/jobs", json=job_body(options={"max_seconds": 4.0, "seed": 1})).json()["id"]
        u = c.get("/v1/usage").json()
        assert u["sim_seconds_today"] == pytest.approx(8.0) and u["limits"]["sim_seconds_per_day"] == 10
        r = c.post("/v1/jobs", json=job_body(options={"max_seconds": 4.0, "seed": 2}))
        assert r.status_code == 429 and r.json()["limit"] == "sim_seconds_per_day"
        assert r.headers["retry-after"] == "7"  # unfinished jobs hold reservations: try again soon
        r = c.post("/v1/batches", json={"scene": job_body()["scene"], "instruction": IDLE, "seeds": [1, 2, 3],
                                        "options": {"max_seconds": 4.0}})
        assert r.status_code == 422  # 12 s never fit in 10 s a day
        ensure_workers(stack, 2)
        for j in (a, b):
            rec = stack.wait_job(c, j)
            assert rec["status"] == "succeeded" and rec["metrics"]["duration_s"] == pytest.approx(1.0, abs=0.05)
        # Reconciled: each job is charged the 1 s it simulated, not the 4 s reserved.
        assert c.get("/v1/usage").json()["sim_seconds_today"] == pytest.approx(2.0, abs=0.1)
        eight = {"actions": [{"do": "idle", "seconds": 8.0}]}  # no max_seconds: the estimate (8 s) is reserved
        c_id = c.post("/v1/jobs", json=job_body(eight)).json()["id"]
        assert c.get("/v1/usage").json()["sim_seconds_today"] == pytest.approx(10.0, abs=0.1)
        assert stack.wait_job(c, c_id)["status"] == "succeeded"
        assert c.get("/v1/usage").json()["sim_seconds_today"] == pytest.approx(10.0, abs=0.1)
        r = c.post("/v1/jobs", json=job_body(options={"max_seconds": 1.0}))
        assert r.status_code == 429
        # Nothing of this key is running any more: the day has to end first.
        assert abs(int(r.headers["retry-after"]) - seconds_to_next_day()) <= 5


def test_running_limit_runs_one_job_at_a_time(stack):
    ensure_workers(stack, 2)
    ten = {"actions": [{"do": "idle", "seconds": 10.0}]}
    with stack.http(KR) as c:
        ids = [c.post("/v1/jobs", json=job_body(ten, options={"seed": i})).json()["id"] for i in range(3)]
        recs = [stack.wait_job(c, j) for j in ids]
        assert all(r["status"] == "succeeded" and r["attempts"] == 1 for r in recs), recs
        spans = sorted((r["started_at"], r["finished_at"]) for r in recs)
        for (s0, e0), (s1, e1) in zip(spans, spans[1:]):
            assert s1 >= e0, spans  # never two at once
        u = c.get("/v1/usage").json()
        assert u["running"] == 0 and u["queued"] == 0 and u["limits"]["max_running"] == 1


def test_limits_and_estimates():
    from services.config import Settings
    from services.quotas import client_id_for, estimate_sim_seconds, limits_for
    from services.schemas import parse_job_request

    from api.auth import client_id_for as api_client_id

    assert client_id_for("abc") == api_client_id("abc")
    s = Settings(quota_overrides=(("*", (("max_running", 2.0),)), (KQ, (("max_queued", 5.0),))))
    assert limits_for(client_id_for(KQ), s) == {"max_queued": 5, "max_running": 2,
                                                "sim_seconds_per_day": s.quota_sim_seconds_per_day}
    assert limits_for(client_id_for("other"), s)["max_queued"] == s.quota_max_queued
    req = parse_job_request(job_body({"actions": [{"do": "walk_to", "position": [3.0, 4.0]},
                                                  {"do": "idle", "seconds": 2.0}]}))
    assert estimate_sim_seconds(req.scene, req.instruction, req.options, s) == pytest.approx(5.0 + 2.0 + 2.0)
    req = parse_job_request(job_body(options={"max_seconds": 3.5}))
    assert estimate_sim_seconds(req.scene, req.instruction, req.options, s) == 3.5
