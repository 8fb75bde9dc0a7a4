"""Webhooks end to end: real receivers on loopback (http.server in a thread), real
worker processes sending them. Signatures, retries with backoff, a dead receiver
(the job's result is unaffected), one delivery per job even when a worker crashed
mid-job, batch webhooks and the callback URL policy."""
from __future__ import annotations

import json
import signal
import warnings

import pytest

from interscene.client import verify_signature, webhook_secret
from pipeline_stack import IDLE, Receiver, closed_port, hold_models, job_body, start_stack  # noqa: F401
from services.schemas import BatchRecord, JobRecord

KEY_A, SECRET_A = "key-a-0123456789", "secret-for-a"
KEY_B = "key-b-9876543210"  # no configured secret: derived from the key
BACKOFF = 0.3


@pytest.fixture(scope="module")
def stack(redis_url, tmp_path_factory, hold_models):  # noqa: F811
    env = {"INTERSCENE_API_KEYS": f"{KEY_A},{KEY_B}", "INTERSCENE_WEBHOOK_SECRETS": f"{KEY_A}={SECRET_A}",
           "INTERSCENE_WEBHOOK_BACKOFF_S": str(BACKOFF), "INTERSCENE_WEBHOOK_MAX_ATTEMPTS": "3",
           "INTERSCENE_WEBHOOK_TIMEOUT_S": "2"}
    with start_stack(redis_url, tmp_path_factory.mktemp("webhooks"), hold_models, env=env, workers=1) as s:
        yield s


def _hits(stack, rx: Receiver, path: str, n: int, timeout: float = 30.0):
    return stack.wait(lambda: rx.for_path(path) if len(rx.for_path(path)) >= n else None, timeout,
                      f"{n} POST(s) on {path}")


def test_signed_delivery_once_per_job(stack):
    meta = {"scene": "hall", "n": 3}
    with Receiver() as rx, stack.http(KEY_A) as c, stack.http(KEY_B) as cb:
        job_a = c.post("/v1/jobs", json=job_body(metadata=meta, callback_url=rx.url("/a"))).json()["id"]
        job_b = cb.post("/v1/jobs", json=job_body(callback_url=rx.url("/b"))).json()["id"]
        assert stack.wait_job(c, job_a)["status"] == "succeeded"
        (hit,) = _hits(stack, rx, "/a", 1)
        assert verify_signature(SECRET_A, hit.body, hit.headers["x-interscene-signature"])
        assert hit.headers["x-interscene-signature"].startswith("sha256=")
        assert not verify_signature(SECRET_A, hit.body + b" ", hit.headers["x-interscene-signature"])
        assert hit.headers["x-interscene-event"] == "job.finished"
        assert hit.headers["x-interscene-delivery"] == f"job:{job_a}"
        assert hit.headers["x-interscene-attempt"] == "1"
        rec = JobRecord.model_validate_json(hit.body)  # the final job record, as GET returns it
        assert rec.id == job_a and rec.status.value == "succeeded" and rec.metadata == meta
        assert json.loads(hit.body) == c.get(f"/v1/jobs/{job_a}").json()
        assert stack.wait_job(cb, job_b)["status"] == "succeeded"
        (hb,) = _hits(stack, rx, "/b", 1)
        assert verify_signature(webhook_secret(KEY_B), hb.body, hb.headers["x-interscene-signature"])
        assert not verify_signature(SECRET_A, hb.body, hb.headers["x-interscene-signature"])
        st = c.get(f"/v1/jobs/{job_a}/webhook").json()
        assert st["state"] == "delivered" and st["attempts"] == 1 and st["last_status"] == 200
        import time

        time.sleep(1.0)
        assert len(rx.for_path("/a")) == 1 and len(rx.for_path("/b")) == 1
        # A job without a callback has no delivery.
        plain = c.post("/v1/jobs", json=job_body()).json()["id"]
        stack.wait_job(c, plain)
        assert c.get(f"/v1/jobs/{plain}/webhook").status_code == 404


def test_receiver_failing_twice_gets_the_third_attempt(stack):
    with Receiver(fail_first=2) as rx, stack.http(KEY_A) as c:
        job_id = c.post("/v1/jobs", json=job_body(callback_url=rx.url("/flaky"))).json()["id"]
        assert stack.wait_job(c, job_id)["status"] == "succeeded"
        hits = _hits(stack, rx, "/flaky", 3)
        assert [h.headers["x-interscene-attempt"] for h in hits] == ["1", "2", "3"]
        assert {h.headers["x-interscene-delivery"] for h in hits} == {f"job:{job_id}"}
        assert all(verify_signature(SECRET_A, h.body, h.headers["x-interscene-signature"]) for h in hits)
        gap1, gap2 = hits[1].at - hits[0].at, hits[2].at - hits[1].at
        assert gap1 >= BACKOFF * 0.9 and gap2 >= 2 * BACKOFF * 0.9, (gap1, gap2)  # exponential backoff
        st = stack.wait(lambda: (lambda s: s if s["state"] == "delivered" else None)(
            c.get(f"/v1/jobs/{job_id}/webhook").json()), 10, "the delivery to be recorded")
        assert st["attempts"] == 3 and st["last_status"] == 200 and st["last_error"] is None


def test_dead_receiver_never_costs_the_result(stack):
    url = f"http://127.0.0.1:{closed_port()}/gone"
    with stack.http(KEY_A) as c:
        job_id = c.post("/v1/jobs", json=job_body(callback_url=url)).json()["id"]
        rec = stack.wait_job(c, job_id)
        assert rec["status"] == "succeeded" and rec["error"] is None
        assert c.get(f"/v1/jobs/{job_id}/clip", params={"format": "npz"}).status_code == 200
        st = stack.wait(lambda: (lambda s: s if s["state"] == "failed" else None)(
            c.get(f"/v1/jobs/{job_id}/webhook").json()), 30, "the delivery to give up")
        assert st["attempts"] == 3 and "connect" in st["last_error"].lower()
        assert c.get(f"/v1/jobs/{job_id}").json()["status"] == "succeeded"  # still
        assert c.get(f"/v1/jobs/{job_id}/clip", params={"format": "json"}).status_code == 200


def test_batch_webhooks_each_job_then_the_batch(stack):
    with Receiver() as rx, stack.http(KEY_A) as c:
        b = c.post("/v1/batches", json={"scene": job_body()["scene"], "instruction": IDLE, "seeds": [1, 2],
                                        "metadata": {"m": 1}, "callback_url": rx.url("/batch")}).json()
        hits = _hits(stack, rx, "/batch", 3)
        events = sorted(h.headers["x-interscene-event"] for h in hits)
        assert events == ["batch.finished", "job.finished", "job.finished"]
        last = [h for h in hits if h.headers["x-interscene-event"] == "batch.finished"][0]
        rec = BatchRecord.model_validate_json(last.body)
        assert rec.id == b["id"] and rec.counts["succeeded"] == 2 and rec.metadata == {"m": 1}
        assert all(verify_signature(SECRET_A, h.body, h.headers["x-interscene-signature"]) for h in hits)
        jobs = {JobRecord.model_validate_json(h.body).id for h in hits if h is not last}
        assert jobs == set(b["job_ids"])
        assert c.get(f"/v1/batches/{b['id']}/webhook").json()["state"] == "delivered"


def test_no_duplicate_webhook_when_a_crashed_workers_job_is_retried(stack):
    """The worker running the job is SIGKILLed; the other takes the job over and
    finishes it: the receiver gets exactly one POST. (Runs last: it kills a worker.)"""
    import time

    from services.queue import JobQueue

    stack.worker("w2")  # idle until it takes the job over
    long = {"actions": [{"do": "idle", "seconds": 60.0}] * 3}
    q = JobQueue()
    with Receiver() as rx, stack.http(KEY_A) as c:
        job_id = c.post("/v1/jobs", json=job_body(long, callback_url=rx.url("/crash"))).json()["id"]
        stack.wait(lambda: c.get(f"/v1/jobs/{job_id}").json()["status"] == "running", 30, "the job to start")
        time.sleep(0.3)
        runner = q.get_raw(job_id)["worker"]
        victim = stack.workers[[f"w{i + 1}" for i in range(len(stack.workers))].index(runner)]
        victim.send_signal(signal.SIGKILL)
        victim.wait(10)
        assert c.get(f"/v1/jobs/{job_id}").json()["status"] == "running"  # it died mid-job
        rec = stack.wait_job(c, job_id, timeout=90)
        assert rec["status"] == "succeeded" and rec["attempts"] == 2, rec
        assert q.get_raw(job_id)["worker"] != runner
        (hit,) = _hits(stack, rx, "/crash", 1)
        assert JobRecord.model_validate_json(hit.body).attempts == 2
        time.sleep(1.0)
        assert len(rx.for_path("/crash")) == 1
        assert c.get(f"/v1/jobs/{job_id}/webhook").json()["attempts"] == 1
    q.close()


def test_callback_url_policy(service_env):
    from services.config import get_settings
    from services.webhooks import check_callback_url

    s = get_settings()
    assert check_callback_url("http://127.0.0.1:9/x", s) is None  # default: local use allowed
    strict = s.with_overrides(callback_allow_private=False)
    for url in ("http://127.0.0.1:9/x", "http://localhost/x", "http://10.1.2.3/x", "http://[::1]/x",
                "http://169.254.169.254/latest", "http://192.168.0.1/"):
        assert check_callback_url(url, strict), url
    assert check_callback_url("https://93.184.216.34/hook", strict) is None
    listed = s.with_overrides(callback_allowed_hosts=("hooks.example.com", ".corp.example"))
    assert check_callback_url("https://hooks.example.com/x", listed, resolve=False) is None
    assert check_callback_url("https://a.corp.example/x", listed, resolve=False) is None
    assert check_callback_url("https://evil.example.com/x", listed)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from fastapi.testclient import TestClient
    from api.app import create_app

    with TestClient(create_app(strict)) as c:
        r = c.post("/v1/jobs", json=job_body(callback_url="http://127.0.0.1:8080/hook"))
        assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["callback_url"], r.text
        r = c.post("/v1/batches", json={"scene": job_body()["scene"], "instruction": IDLE,
                                        "callback_url": "http://localhost/hook"})
        assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["callback_url"], r.text
        r = c.post("/v1/jobs", json=job_body(callback_url="http://user:pw@example.com/hook"))
        assert r.status_code == 422 and "credentials" in r.text
