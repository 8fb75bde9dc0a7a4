"""Batches end to end on a real Redis with real worker processes: fan-out into jobs,
counts per status, metadata round trips, one scene build per worker and one mesh
decomposition per host, cancel, validation and idempotency."""
from __future__ import annotations

import copy
import io

import numpy as np
import pytest

from pipeline_stack import IDLE, LIVING_ROOM, hold_models, job_body, start_stack  # noqa: F401

WORKERS = 2


@pytest.fixture(scope="module")
def stack(redis_url, tmp_path_factory, hold_models):  # noqa: F811
    with start_stack(redis_url, tmp_path_factory.mktemp("batches"), hold_models,
                     env={"INTERSCENE_MAX_BATCH_JOBS": "60"}, workers=WORKERS) as s:
        yield s


def room(shift: float = 0.0) -> dict:
    """The living room (it has a mesh object); `shift` moves the counter a little so
    the scene's content hash (and the model cache entry) is new."""
    sc = copy.deepcopy(LIVING_ROOM)
    for o in sc["objects"]:
        if o["id"] == "counter":
            o["pose"]["position"][0] += shift
    return sc


def test_batch_fans_out_counts_and_builds_the_scene_once_per_worker(stack):
    meta = {"run": "r-1", "nested": {"list": [1, 2.5, None, "ü"]}, "flag": True}
    body = {"scene": room(0.013), "instructions": [IDLE, {"actions": [{"do": "idle", "seconds": 0.5}]}],
            "seeds": {"start": 7, "count": 3}, "metadata": meta, "options": {"formats": ["npz", "json"]}}
    with stack.http() as c:
        r = c.post("/v1/batches", json=body)
        assert r.status_code == 202, r.text
        b = r.json()
        assert r.headers["location"] == f"/v1/batches/{b['id']}"
        assert b["total"] == 6 and len(b["job_ids"]) == 6 and len(set(b["job_ids"])) == 6
        assert b["seeds"] == [7, 8, 9] and b["instructions"] == 2 and b["metadata"] == meta
        assert sum(b["counts"].values()) == 6 and b["status"] == "running"

        def done():
            rec = c.get(f"/v1/batches/{b['id']}").json()
            assert sum(rec["counts"].values()) == 6, rec["counts"]
            return rec if rec["status"] == "finished" else None

        rec = stack.wait(done, 90, "the batch to finish")
        assert rec["counts"] == {"queued": 0, "running": 0, "succeeded": 6, "failed": 0, "canceled": 0}
        assert rec["finished_at"] is not None and rec["metadata"] == meta
        jobs = [c.get(f"/v1/jobs/{j}").json() for j in rec["job_ids"]]
        for i, job in enumerate(jobs):
            assert job["batch_id"] == b["id"] and job["batch_index"] == i
            assert job["metadata"] == meta  # the batch's metadata, untouched, on every job
            assert job["metrics"]["seed"] == [7, 8, 9][i % 3]
            assert job["metrics"]["duration_s"] == pytest.approx(1.0 if i < 3 else 0.5, abs=0.05)
        # Built once per worker process that ran a job of this (new) scene, not once per job.
        built = [j for j in jobs if j["metrics"]["scene_cache"] == "miss"]
        assert 1 <= len(built) <= WORKERS, [j["metrics"]["scene_cache"] for j in jobs]
        assert all(j["metrics"]["timings"]["scene_build_s"] > 0 for j in built)
        assert all(j["metrics"]["timings"]["scene_build_s"] == 0 for j in jobs if j not in built)
        # The mesh was decomposed once for the host: one entry in the shared hull cache.
        hulls = list((stack.tmp / "cache" / "hulls").glob("*.npz"))
        assert len(hulls) == 1, hulls
        clip = c.get(f"/v1/jobs/{rec['job_ids'][4]}/clip", params={"format": "npz"})
        assert clip.status_code == 200
        with np.load(io.BytesIO(clip.content)) as z:
            assert len(z.files) > 0
    from services.queue import JobQueue

    q = JobQueue()
    try:  # the scene stored for the batch is dropped once its last job finished
        assert not q.r.exists(q.batch_key(b["id"]) + ":scene")
        assert q.r.ttl(q.batch_key(b["id"])) > 0
    finally:
        q.close()


def test_cancel_a_batch(stack):
    long_idle = {"actions": [{"do": "idle", "seconds": 30.0}]}
    body = {"scene": room(), "instruction": long_idle, "seeds": list(range(40))}
    with stack.http() as c:
        b = c.post("/v1/batches", json=body).json()
        r = c.delete(f"/v1/batches/{b['id']}")
        assert r.status_code == 200, r.text
        rec = r.json()
        assert rec["cancel_requested"] is True and rec["counts"]["queued"] == 0
        assert rec["counts"]["canceled"] >= 40 - 2 * WORKERS  # at most what the workers had started
        rec = stack.wait(lambda: (lambda x: x if x["status"] == "finished" else None)(
            c.get(f"/v1/batches/{b['id']}").json()), 60, "the canceled batch to finish")
        counts = rec["counts"]
        assert counts["queued"] == counts["running"] == 0 and counts["canceled"] >= 40 - 2 * WORKERS
        assert sum(counts.values()) == 40
        assert c.delete(f"/v1/batches/{b['id']}").status_code == 200  # again: nothing left to do
        assert c.delete("/v1/batches/" + "0" * 24).status_code == 404
        assert c.get("/v1/batches/nope").status_code == 404


@pytest.mark.parametrize("mutate,loc", [
    (lambda b: b.update(instructions=[IDLE]), ["body"]),  # both instruction and instructions
    (lambda b: b.update(seeds={"start": 0, "count": 61}), ["body"]),  # over INTERSCENE_MAX_BATCH_JOBS
    (lambda b: b.update(seeds=[1, 1]), ["seeds"]),
    (lambda b: (b.pop("instruction"), b.update(instructions=[IDLE, {"actions": [{"do": "sit", "object": "x"}]}])),
     ["instructions", 1, "actions", 0, "object"]),
    (lambda b: b.update(callback_url="ftp://example.com/x"), ["callback_url"]),
    (lambda b: b.update(metadata={"a": float("inf")}), ["metadata"]),
])
def test_bad_batches_are_422_naming_the_field(stack, mutate, loc):
    body = {"scene": room(), "instruction": IDLE, "seeds": {"start": 0, "count": 2}}
    mutate(body)
    with stack.http() as c:
        r = c.post("/v1/batches", content=__import__("json").dumps(body, allow_nan=True),
                   headers={"Content-Type": "application/json"})
        assert r.status_code == 422, r.text
        detail = r.json()["detail"]
        if loc == ["body"]:
            assert detail and detail[0]["loc"] in ([], ["body"]), detail
        else:
            assert any(d["loc"][:len(loc)] == loc for d in detail), detail


def test_batch_idempotency_key(stack):
    body = {"scene": room(), "instruction": IDLE, "seeds": [3], "options": {"max_seconds": 2.0}}
    with stack.http() as c:
        h = {"Idempotency-Key": "batch-abc"}
        a = c.post("/v1/batches", json=body, headers=h)
        b = c.post("/v1/batches", json=body, headers=h)
        assert a.status_code == b.status_code == 202
        assert a.json()["id"] == b.json()["id"] and b.headers.get("idempotent-replayed") == "true"
        other = dict(body, seeds=[4])
        assert c.post("/v1/batches", json=other, headers=h).status_code == 409
        # A job submit with the same key is a different namespace.
        assert c.post("/v1/jobs", json=job_body(), headers=h).status_code == 202


def test_job_metadata_round_trip(stack):
    meta = {"ticket": 42, "tags": ["a", "b"], "deep": {"x": {"y": [1, {"z": None}]}}, "text": "日本"}
    with stack.http() as c:
        job_id = c.post("/v1/jobs", json=job_body(metadata=meta)).json()["id"]
        assert c.get(f"/v1/jobs/{job_id}").json()["metadata"] == meta
        rec = stack.wait_job(c, job_id)
        assert rec["status"] == "succeeded" and rec["metadata"] == meta
        listed = {j["id"]: j for j in c.get("/v1/jobs", params={"limit": 50}).json()["jobs"]}
        assert listed[job_id]["metadata"] == meta
