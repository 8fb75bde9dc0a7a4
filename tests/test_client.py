"""interscene.client (sync and async) and `interscene submit` against a real server
and worker: submit, wait (events stream and polling), download, batches, usage and
errors carrying the API's field errors."""
from __future__ import annotations

import asyncio
import json
import subprocess
import sys

import httpx
import pytest

from interscene.client import (
    AsyncClient,
    Client,
    Conflict,
    InvalidRequest,
    NotFound,
    QuotaExceeded,
    Unauthorized,
    WaitTimeout,
)
from pipeline_stack import IDLE, SCENE, hold_models, start_stack  # noqa: F401
from services.schemas import BatchRecord, JobOptions, JobRecord, UsageRecord

KEY, SMALL = "client-key-123", "client-small-456"
LONG = {"actions": [{"do": "idle", "seconds": 60.0}] * 9}


@pytest.fixture(scope="module")
def stack(redis_url, tmp_path_factory, hold_models):  # noqa: F811
    env = {"INTERSCENE_API_KEYS": f"{KEY},{SMALL}",
           "INTERSCENE_QUOTAS": json.dumps({SMALL: {"sim_seconds_per_day": 1}})}
    with start_stack(redis_url, tmp_path_factory.mktemp("client"), hold_models, env=env, workers=1) as s:
        yield s


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("client-files")
    (d / "scene.json").write_text(json.dumps(SCENE))
    (d / "idle.json").write_text(json.dumps(IDLE))
    return d


@pytest.mark.parametrize("use_sse", [True, False], ids=["events", "polling"])
def test_submit_wait_download(stack, files, tmp_path, use_sse):
    seen: list[JobRecord] = []
    with Client(stack.base, KEY, use_sse=use_sse) as c:
        job = c.submit(files / "scene.json", files / "idle.json", options=JobOptions(seed=3),
                       metadata={"who": "client"}, idempotency_key=f"client-{use_sse}")
        assert job.status.value == "queued"
        assert c.submit(files / "scene.json", files / "idle.json", options=JobOptions(seed=3),
                        metadata={"who": "client"}, idempotency_key=f"client-{use_sse}").id == job.id
        rec = c.wait(job.id, timeout=60, progress=seen.append)
        assert isinstance(rec, JobRecord) and rec.status.value == "succeeded" and rec.metadata == {"who": "client"}
        assert seen and seen[-1].status.value == "succeeded" and all(isinstance(r, JobRecord) for r in seen)
        assert rec.metrics["seed"] == 3
        if use_sse:  # the events stream was followed where the server has one
            has_events = "/v1/jobs/{job_id}/events" in httpx.get(f"{stack.base}/openapi.json").json()["paths"]
            assert c.use_sse is has_events
        p = c.download(job.id, "npz", tmp_path)
        assert p == tmp_path / f"{job.id}.npz"
        raw = httpx.get(f"{stack.base}/v1/jobs/{job.id}/clip", params={"format": "npz"},
                        headers={"Authorization": f"Bearer {KEY}"}).content
        assert p.read_bytes() == raw and len(raw) > 0
        q = c.download(job.id, "json", tmp_path / "sub" / "clip.json")
        assert json.loads(q.read_text()) and q.name == "clip.json"
        assert c.get(job.id).model_dump() == rec.model_dump()


def test_errors_carry_the_api_field_errors(stack):
    with Client(stack.base, KEY) as c:
        with pytest.raises(InvalidRequest) as e:
            c.submit(SCENE, {"actions": [{"do": "sit", "object": "nope"}]})
        assert e.value.status == 422 and e.value.errors[0].loc == ["instruction", "actions", 0, "object"]
        assert "unknown object id" in e.value.errors[0].msg
        with pytest.raises(InvalidRequest) as e:
            c.submit_batch(SCENE, [IDLE], seeds=[1, 1])
        assert e.value.errors[0].loc == ["seeds"]
        with pytest.raises(NotFound):
            c.get("0" * 24)
        with pytest.raises(NotFound):
            c.download("0" * 24, "npz", "/tmp/never")
        job = c.submit(SCENE, LONG)
        with pytest.raises(WaitTimeout) as t:
            c.wait(job.id, timeout=0.3)
        assert t.value.record is not None and not t.value.record.status.finished
        c.cancel(job.id)
        assert c.wait(job.id, timeout=30).status.value == "canceled"
        with pytest.raises(Conflict):
            c.download(job.id, "npz", "/tmp/never")
    with Client(stack.base, "wrong-key") as c, pytest.raises(Unauthorized):
        c.usage()
    with Client(stack.base, SMALL) as c:
        with pytest.raises(QuotaExceeded) as q:
            c.submit(SCENE, IDLE, options={"max_seconds": 2.0})
        assert q.value.status == 429 and q.value.retry_after > 0 and q.value.limit == "sim_seconds_per_day"


def test_batches_and_usage(stack):
    with Client(stack.base, KEY) as c:
        b = c.submit_batch(SCENE, IDLE, seeds=range(5, 8), metadata={"b": 1})
        assert isinstance(b, BatchRecord) and b.total == 3 and b.seeds == [5, 6, 7]
        done = c.wait_batch(b.id, timeout=60)
        assert done.status.value == "finished" and done.counts["succeeded"] == 3
        assert c.get_batch(b.id).job_ids == b.job_ids
        assert c.cancel_batch(b.id).counts["succeeded"] == 3  # nothing left to cancel
        u = c.usage()
        assert isinstance(u, UsageRecord) and u.queued == 0 and u.sim_seconds_today > 0


def test_async_client(stack, tmp_path):
    async def main():
        async with AsyncClient(stack.base, KEY) as c:
            job = await c.submit(SCENE, IDLE, options={"seed": 9}, metadata={"a": True})
            rec = await c.wait(job.id, timeout=60)
            assert rec.status.value == "succeeded" and rec.metadata == {"a": True}
            p = await c.download(job.id, "npz", tmp_path)
            assert p.stat().st_size > 0
            b = await c.submit_batch(SCENE, [IDLE, IDLE], seeds={"start": 0, "count": 1})
            assert (await c.wait_batch(b.id, timeout=60)).counts["succeeded"] == 2
            assert (await c.usage()).queued == 0
            with pytest.raises(InvalidRequest):
                await c.submit(SCENE, {"actions": []})

    asyncio.run(main())


def test_cli_submit_wait(stack, files, tmp_path):
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "interscene.cli", "submit", str(files / "scene.json"),
                        str(files / "idle.json"), "--server", stack.base, "--api-key", KEY, "--seed", "4",
                        "--wait", "-o", str(out), "--formats", "npz,json", "-q"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    job_id = r.stdout.split()[0]
    assert len(job_id) == 24 and "succeeded" in r.stderr
    assert (out / "clip.npz").stat().st_size > 0 and json.loads((out / "clip.json").read_text())
    rec = JobRecord.model_validate_json((out / "record.json").read_text())
    assert rec.id == job_id and rec.metrics["seed"] == 4
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"actions": [{"do": "fly"}]}))
    r = subprocess.run([sys.executable, "-m", "interscene.cli", "submit", str(files / "scene.json"), str(bad),
                        "--server", stack.base, "--api-key", KEY], capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "instruction.actions.0" in r.stderr


def test_webhook_inbox_verifies_and_drops_repeats():
    import json as _json

    from interscene.client import WebhookInbox
    from services.webhooks import sign

    secret = "s3cret"
    inbox = WebhookInbox(secret=secret, remember=2)

    def post(delivery, attempt, body=None):
        body = body or _json.dumps({"id": delivery.split(":")[1], "status": "succeeded"}).encode()
        return {"X-Interscene-Delivery": delivery, "X-Interscene-Attempt": str(attempt),
                "X-Interscene-Signature": sign(secret, body)}, body

    assert inbox.accept(*post("job:a", 1))["id"] == "a"
    assert inbox.accept(*post("job:a", 2)) is None  # the repost after a worker crash
    assert inbox.accept(*post("job:b", 1))["id"] == "b"
    assert inbox.repeats == 1
    headers, body = post("job:c", 1)
    with pytest.raises(ValueError, match="Signature"):
        inbox.accept(headers, body + b" ")
    with pytest.raises(ValueError, match="Delivery"):
        inbox.accept({k: v for k, v in headers.items() if k != "X-Interscene-Delivery"}, body)
    inbox.accept(headers, body)
    inbox.accept(*post("job:d", 1))  # remembers the last 2: a is forgotten
    assert inbox.accept(*post("job:a", 3)) is not None
