"""REST API on a real Redis: in-process through the ASGI app, plus one check of the
real `interscene serve` process."""
from __future__ import annotations

import json
import socket
import warnings

import httpx
import pytest

from services.config import get_settings
from services.queue import JobQueue
from services.schemas import JobResult
from services.storage import LocalStorage, result_name

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    from fastapi.testclient import TestClient

from api.app import create_app


def body(**over):
    b = {
        "scene": {"objects": [{"id": "chair1", "kind": "chair", "pose": {"position": [2, 0, 0], "yaw_deg": 180}}],
                  "character": {"position": [0, 0]}},
        "instruction": {"actions": [{"do": "walk_to", "position": [1.0, 0.0]}]},
    }
    b.update(over)
    return b


@pytest.fixture
def client(service_env):
    with TestClient(create_app(), raise_server_exceptions=False) as c:
        yield c


def test_startup_freezes_the_loaded_heap_out_of_the_collector(client):
    """The app's startup moves what it loaded out of the GC's generations (full
    collections over it stalled submits for tens of ms: bench/bench_api.py)."""
    import gc

    assert gc.get_freeze_count() > 10_000
    assert client.get("/healthz").status_code == 200


def finish_job(job_id: str, files: dict[str, bytes], error: str | None = None):
    """Complete a queued job the way a worker does (without a pipeline)."""
    from worker.main import Worker

    q = JobQueue()
    storage = LocalStorage(get_settings().storage_dir)
    w = Worker(queue=q, storage=storage, run_job=lambda *a: JobResult(files=files, metrics={"m": 1}, error=error),
               name="api-test", settings=get_settings())
    while True:
        d = q.fetch("api-test", 50)
        assert d is not None
        if d.job_id == job_id:
            return w.process(d)
        q.r.xack(q.stream, "workers", d.entry_id)


def test_submit_and_get(client):
    r = client.post("/v1/jobs", json=body(metadata={"ticket": 42}))
    assert r.status_code == 202, r.text
    job = r.json()
    assert set(job) == {"id", "status"} and job["status"] == "queued"
    assert r.headers["location"] == f"/v1/jobs/{job['id']}"
    rec = client.get(f"/v1/jobs/{job['id']}").json()
    assert rec["status"] == "queued" and rec["progress"] == 0 and rec["error"] is None
    assert rec["metadata"] == {"ticket": 42} and rec["metrics"] is None and rec["attempts"] == 0
    for bad in ("0" * 24, "nope", "../etc"):
        r = client.get(f"/v1/jobs/{bad}")
        assert r.status_code == 404 and "not found" in r.json()["detail"].lower()


@pytest.mark.parametrize("mutate,loc,needle", [
    (lambda b: b["scene"]["character"].update(position=[float("nan"), 0]), ["scene", "character", "position", 0], "finite"),
    (lambda b: b["instruction"]["actions"].append({"do": "sit", "object": "chair2"}), ["instruction", "actions", 1, "object"], "unknown object id"),
    (lambda b: b["scene"]["objects"][0].update(colour="red"), ["scene", "objects", 0, "colour"], "unknown field"),
    (lambda b: b["scene"].pop("character"), ["scene", "character"], "required"),
    (lambda b: b["instruction"]["actions"].append({"do": "fly"}), ["instruction", "actions", 1], "does not match"),
    (lambda b: b.update(options={"formats": ["fbx"]}), ["options", "formats", 0], "npz"),
    (lambda b: b["scene"]["character"].update(position=[2, 0]), ["scene", "character", "position"], "inside object"),
])
def test_bad_input_is_a_422_naming_the_field(client, mutate, loc, needle):
    b = body()
    mutate(b)
    r = client.post("/v1/jobs", content=json.dumps(b), headers={"content-type": "application/json"})
    assert r.status_code == 422, r.text
    detail = r.json()["detail"]
    assert loc in [d["loc"] for d in detail], detail
    assert needle in next(d["msg"] for d in detail if d["loc"] == loc)


@pytest.mark.parametrize("raw", [b"", b"{", b"[1, 2]", b'"scene"', b"\xff\xfe", b"[" * 100_000 + b"]" * 100_000,
                                 b'{"scene": 1e999}'])
def test_garbage_bodies_are_422_not_500(client, raw):
    r = client.post("/v1/jobs", content=raw, headers={"content-type": "application/json"})
    assert r.status_code == 422, r.text
    assert r.json()["detail"][0]["loc"] is not None and r.json()["detail"][0]["msg"]


def test_body_size_limit(service_env, monkeypatch):
    from services.config import reset_settings

    monkeypatch.setenv("INTERSCENE_MAX_BODY_BYTES", "1000")
    reset_settings()
    with TestClient(create_app(), raise_server_exceptions=False) as c:
        r = c.post("/v1/jobs", content=b"x" * 2000)
        assert r.status_code == 413 and "larger than 1000" in r.json()["detail"]

        def chunks():  # no Content-Length: counted while streaming
            for _ in range(20):
                yield b"y" * 100

        r = c.post("/v1/jobs", content=chunks())
        assert r.status_code == 413
        assert c.post("/v1/jobs", json=body()).status_code == 202


def test_idempotency_key(client):
    h = {"Idempotency-Key": "order-123"}
    a = client.post("/v1/jobs", json=body(), headers=h)
    b = client.post("/v1/jobs", json=body(), headers=h)
    assert a.status_code == b.status_code == 202 and a.json()["id"] == b.json()["id"]
    assert b.headers.get("idempotent-replayed") == "true"
    c = client.post("/v1/jobs", json=body(options={"seed": 9}), headers=h)
    assert c.status_code == 409 and a.json()["id"] in c.json()["detail"]
    bad = client.post("/v1/jobs", json=body(), headers={"Idempotency-Key": "has space"})
    assert bad.status_code == 422 and bad.json()["detail"][0]["loc"] == ["header", "Idempotency-Key"]


def test_list_pages_and_filter(client):
    ids = [client.post("/v1/jobs", json=body(options={"seed": i})).json()["id"] for i in range(5)]
    client.delete(f"/v1/jobs/{ids[1]}")
    seen, cursor = [], None
    while True:
        params = {"limit": 2, **({"cursor": cursor} if cursor else {})}
        page = client.get("/v1/jobs", params=params).json()
        seen += [j["id"] for j in page["jobs"]]
        cursor = page["next_cursor"]
        if not cursor:
            break
    assert seen == ids[::-1]
    canceled = client.get("/v1/jobs", params={"status": "canceled"}).json()["jobs"]
    assert [j["id"] for j in canceled] == [ids[1]]
    assert client.get("/v1/jobs", params={"limit": 0}).status_code == 422
    assert client.get("/v1/jobs", params={"status": "bogus"}).status_code == 422
    assert client.get("/v1/jobs", params={"cursor": "../x"}).status_code == 422


def test_cancel_and_clip_states(client):
    job_id = client.post("/v1/jobs", json=body()).json()["id"]
    r = client.get(f"/v1/jobs/{job_id}/clip")
    assert r.status_code == 404 and "not available yet" in r.json()["detail"]
    r = client.delete(f"/v1/jobs/{job_id}")
    assert r.status_code == 200 and r.json()["status"] == "canceled"
    r = client.get(f"/v1/jobs/{job_id}/clip?format=json")
    assert r.status_code == 409 and "canceled" in r.json()["detail"]
    assert client.delete("/v1/jobs/" + "a" * 24).status_code == 404


def test_clip_download_after_success(client):
    job_id = client.post("/v1/jobs", json=body(options={"formats": ["npz"]})).json()["id"]
    assert finish_job(job_id, {"npz": b"\x93NUMPY-ish"}) == "succeeded"
    rec = client.get(f"/v1/jobs/{job_id}").json()
    assert rec["status"] == "succeeded" and rec["formats"] == ["npz"] and rec["metrics"] == {"m": 1}
    r = client.get(f"/v1/jobs/{job_id}/clip?format=npz")
    assert r.status_code == 200 and r.content == b"\x93NUMPY-ish"
    assert job_id in r.headers["content-disposition"]
    r = client.get(f"/v1/jobs/{job_id}/clip?format=json")
    assert r.status_code == 404 and "available: npz" in r.json()["detail"]
    assert client.get(f"/v1/jobs/{job_id}/clip?format=fbx").status_code == 422
    r = client.delete(f"/v1/jobs/{job_id}")
    assert r.status_code == 409 and "already succeeded" in r.json()["detail"]


def test_failed_job_serves_partial_clip(client):
    job_id = client.post("/v1/jobs", json=body()).json()["id"]
    assert finish_job(job_id, {"json": b'{"partial": true}'}, error="the character fell at t=3.2 s") == "failed"
    rec = client.get(f"/v1/jobs/{job_id}").json()
    assert rec["status"] == "failed" and rec["error"] == "the character fell at t=3.2 s"
    r = client.get(f"/v1/jobs/{job_id}/clip?format=json")
    assert r.status_code == 200 and r.headers["x-clip-partial"] == "true" and r.json() == {"partial": True}


def test_failed_job_without_files_is_409(client):
    job_id = client.post("/v1/jobs", json=body()).json()["id"]
    assert finish_job(job_id, {}, error="diverged") == "failed"
    r = client.get(f"/v1/jobs/{job_id}/clip")
    assert r.status_code == 409 and "diverged" in r.json()["detail"]


def test_validate_endpoint(client):
    ok = client.post("/v1/scenes/validate", json={"scene": body()["scene"], "instruction": body()["instruction"]})
    assert ok.status_code == 200 and ok.json()["ok"] is True
    assert client.post("/v1/scenes/validate", json=body()["scene"]).json()["ok"] is True
    r = client.post("/v1/scenes/validate", json={"scene": body()["scene"],
                                                 "instruction": {"actions": [{"do": "sit", "object": "x"}]}})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["instruction", "actions", 0, "object"]
    r = client.post("/v1/scenes/validate", json={"scene": {"character": {"position": [0, "a"]}}})
    assert r.status_code == 422 and r.json()["detail"][0]["loc"] == ["scene", "character", "position", 1]


def test_schemas_docs_health(client):
    s = client.get("/v1/schema/scene").json()
    assert "objects" in s["properties"]
    assert "actions" in client.get("/v1/schema/instruction").json()["properties"]
    assert client.get("/docs").status_code == 200
    spec = client.get("/openapi.json").json()
    assert "/v1/jobs" in spec["paths"] and "JobRequest" in spec["components"]["schemas"]
    assert "Scene" in spec["components"]["schemas"]
    assert client.get("/healthz").json() == {"status": "ok"}
    assert client.get("/readyz").json()["redis"] is True


def test_metrics(client):
    client.post("/v1/jobs", json=body())
    client.get("/v1/jobs/" + "0" * 24)
    text = client.get("/metrics").text
    assert "interscene_jobs_submitted_total 1.0" in text
    assert 'interscene_jobs_finished_total{status="canceled"} 0.0' in text
    assert 'interscene_http_request_duration_seconds_count{method="POST",route="/v1/jobs",status="202"} 1.0' in text
    assert 'route="/v1/jobs/{job_id}",status="404"' in text  # templates, not raw paths


def test_input_error_from_a_component_is_422(service_env):
    from services.errors import InputError

    app = create_app()

    @app.get("/boom")
    def boom():
        raise InputError(["scene", "objects", 0, "mesh"], "no seat found")

    @app.get("/crash")
    def crash():
        raise RuntimeError("secret internals")

    with TestClient(app, raise_server_exceptions=False) as c:
        r = c.get("/boom")
        assert r.status_code == 422
        assert r.json()["detail"][0] == {"loc": ["scene", "objects", 0, "mesh"], "msg": "no seat found",
                                         "type": "input_error"}
        r = c.get("/crash")
        assert r.status_code == 500 and r.json() == {"detail": "internal server error"}


def test_api_keys(service_env, monkeypatch):
    from services.config import reset_settings

    monkeypatch.setenv("INTERSCENE_API_KEYS", "k-one, k-two")
    reset_settings()
    with TestClient(create_app(), raise_server_exceptions=False) as c:
        assert c.post("/v1/jobs", json=body()).status_code == 401
        r = c.post("/v1/jobs", json=body(), headers={"Authorization": "Bearer wrong"})
        assert r.status_code == 401 and r.headers["www-authenticate"] == "Bearer"
        assert c.get("/v1/jobs", headers={"Authorization": "Basic k-one"}).status_code == 401
        assert c.post("/v1/jobs", json=body(), headers={"Authorization": "Bearer k-two"}).status_code == 202
        assert c.get("/metrics").status_code == 401
        assert c.get("/metrics", headers={"Authorization": "Bearer k-one"}).status_code == 200
        assert c.get("/healthz").status_code == 200 and c.get("/readyz").status_code == 200
        # Idempotency keys are per API key.
        h1 = {"Authorization": "Bearer k-one", "Idempotency-Key": "same"}
        h2 = {"Authorization": "Bearer k-two", "Idempotency-Key": "same"}
        assert c.post("/v1/jobs", json=body(), headers=h1).json()["id"] != \
            c.post("/v1/jobs", json=body(), headers=h2).json()["id"]


def test_redis_down_is_503_not_500(service_env, monkeypatch):
    from services.config import reset_settings

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    monkeypatch.setenv("REDIS_URL", f"redis://127.0.0.1:{port}/0")
    reset_settings()
    with TestClient(create_app(), raise_server_exceptions=False) as c:
        assert c.get("/healthz").status_code == 200
        assert c.get("/readyz").status_code == 503
        r = c.post("/v1/jobs", json=body())
        assert r.status_code == 503 and "unavailable" in r.json()["detail"]
        assert c.get("/metrics").status_code == 200


def test_interscene_serve_process(procs):
    base = procs.serve()
    with httpx.Client(base_url=base, timeout=10) as h:
        assert h.get("/healthz").json() == {"status": "ok"}
        assert h.get("/readyz").status_code == 200
        r = h.post("/v1/jobs", json=body())
        assert r.status_code == 202
        assert h.get(f"/v1/jobs/{r.json()['id']}").json()["status"] == "queued"
        r = h.post("/v1/jobs", content=b"x" * (26 * 1024 * 1024))
        assert r.status_code == 413
