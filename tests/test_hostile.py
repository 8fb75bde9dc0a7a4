"""Hostile input against a real `interscene serve` (+ one worker on the stand-in
hold policy for the cases that must reach the simulation).

1. schemathesis: requests generated from /openapi.json for every operation
   (HOSTILE_REQUESTS total, ~500 in make test, 5,000 in test-slow): no 5xx ever;
   every 422 is {"detail": [{"loc": [non-empty], "msg": ...}]} naming the field,
   every other 4xx carries a "detail" message.
2. Hand-written: degenerate and over-limit meshes, base64 whose decoded size is
   huge, deeply nested JSON, 100 MB bodies (413 before being read whole: the
   server's RSS must not jump), path traversal in mesh paths (incl. a symlink in
   the mesh directory), a character starting inside a box (fails cleanly with a
   reason or is refused; never stuck in running), Inf in the state, the worker's
   wall-clock limit (failed + partial clip over HTTP).
"""
from __future__ import annotations

import base64
import json
import os
import socket
import time
from pathlib import Path

import httpx
import numpy as np
import pytest

from pipeline_stack import SCENE, hold_models, job_body, start_stack  # noqa: F401  (fixture)

FINISHED = ("succeeded", "failed", "canceled")


def _rss_kb(pid: int) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    return 0


def _server_pid(st) -> int:
    return next(p for p in st.procs.procs if "serve" in p.args).pid


@pytest.fixture(scope="module")
def hostile(redis_url, tmp_path_factory, hold_models):
    tmp = tmp_path_factory.mktemp("hostile")
    mesh_dir = tmp / "meshes"
    mesh_dir.mkdir()
    (mesh_dir / "escape.obj").symlink_to("/etc/passwd")
    env = {"INTERSCENE_MESH_DIR": str(mesh_dir), "INTERSCENE_MAX_MESH_B64_BYTES": str(1024 * 1024),
           "INTERSCENE_MAX_TOTAL_MESH_B64_BYTES": str(2 * 1024 * 1024), "INTERSCENE_MESH_MAX_FACES": "1000",
           # the grace covers writing the partial clip: 2 s of idle simulated ~19,000
           # frames, whose clip and metrics took another 1.7 s (the default grace is 30 s)
           "INTERSCENE_JOB_WALL_CLOCK_S": "2", "INTERSCENE_JOB_KILL_GRACE_S": "10",
           # room for a job that cannot finish in 2 s on any machine (CI ran 9 minutes of idle in under 2 s)
           "INTERSCENE_MAX_SIM_SECONDS": "3840", "INTERSCENE_MAX_ACTIONS": "64"}
    with start_stack(redis_url, tmp, hold_models, env=env, workers=1) as st:
        st.mesh_dir = mesh_dir
        yield st


# ---------------------------------------------------------------------------
# 1. schemathesis
# ---------------------------------------------------------------------------


def _check_4xx(status: int, body: bytes, what: str) -> str | None:
    try:
        doc = json.loads(body)
    except ValueError:
        return f"{what}: {status} without a JSON body: {body[:200]!r}"
    detail = doc.get("detail") if isinstance(doc, dict) else None
    if status == 422:
        if not isinstance(detail, list) or not detail:
            return f"{what}: 422 without a list of field errors: {body[:300]!r}"
        for e in detail:
            if not (isinstance(e, dict) and isinstance(e.get("loc"), list) and e["loc"] and e.get("msg")):
                return f"{what}: 422 entry without loc/msg: {e!r}"
    elif not detail:
        return f"{what}: {status} without a detail message: {body[:300]!r}"
    return None


def run_schemathesis(base: str, total: int) -> dict:
    schemathesis = pytest.importorskip("schemathesis")
    from hypothesis import HealthCheck, Phase, given, settings, strategies as hst

    schema = schemathesis.openapi.from_url(f"{base}/openapi.json")
    ops = []
    for res in schema.get_all_operations():
        op = res.ok()
        if op.path.endswith("/events"):
            continue  # SSE: streams until the job ends (not a request/response endpoint)
        ops.append(op)
    per_op = max(5, total // len(ops))
    counts = {"requests": 0, "5xx": 0, "by_status": {}, "operations": len(ops)}
    problems: list[str] = []
    http = httpx.Client(base_url=base, timeout=30)

    from hypothesis import seed as hseed

    def make_probe(op, rnd):
        what = f"{op.method.upper()} {op.path}"

        @hseed(rnd)
        @settings(max_examples=per_op, deadline=None, database=None,
                  phases=[Phase.explicit, Phase.generate] if rnd == 0 else [Phase.generate],
                  suppress_health_check=list(HealthCheck))
        @given(case=op.as_strategy())
        def probe(case):
            kw = case.as_transport_kwargs(base_url=base)
            path = kw["url"][len(base):] if kw["url"].startswith(base) else kw["url"]
            headers = {k: v for k, v in (kw.get("headers") or {}).items()
                       if k.lower() not in ("content-length", "host", "transfer-encoding")}
            content = kw.get("data")
            if content is None and kw.get("json") is not None:
                content = json.dumps(kw["json"]).encode()
                headers.setdefault("Content-Type", "application/json")
            try:
                r = http.request(kw["method"], path, params=kw.get("params"), headers=headers, content=content,
                                 cookies=kw.get("cookies"))
            except httpx.InvalidURL:
                return  # a request the client library itself refuses to send
            counts["requests"] += 1
            counts["by_status"][r.status_code] = counts["by_status"].get(r.status_code, 0) + 1
            if r.status_code >= 500:
                counts["5xx"] += 1
                problems.append(f"{what}: {r.status_code} {r.text[:300]} for {kw.get('params')} "
                                f"{str(content)[:300]}")
            elif 400 <= r.status_code < 500:
                p = _check_4xx(r.status_code, r.content, what)
                if p:
                    problems.append(p)

        return probe

    # Operations with small input spaces (no parameters) run out of new examples
    # early: more rounds with other seeds until the total is reached.
    rnd = 0
    while counts["requests"] < total and rnd < 40:
        for op in ops:
            make_probe(op, rnd)()
        rnd += 1
    counts["rounds"] = rnd
    http.close()
    counts["problems"] = problems[:20]
    counts["by_status"] = {str(k): v for k, v in sorted(counts["by_status"].items())}
    print("SCHEMATHESIS", json.dumps(counts))
    return counts


def _schemathesis_case(hostile, total: int):
    res = run_schemathesis(hostile.base, total)
    assert res["5xx"] == 0, res
    assert not res["problems"], res
    assert res["requests"] >= total * 0.8, res


def test_schemathesis_short(hostile):
    _schemathesis_case(hostile, int(os.environ.get("HOSTILE_REQUESTS", "500")))


@pytest.mark.slow
def test_schemathesis_5000(hostile):
    _schemathesis_case(hostile, 5000)


# ---------------------------------------------------------------------------
# 2. Hand-written cases
# ---------------------------------------------------------------------------


def _mesh_obj(data: bytes, fmt: str = "obj", **over) -> dict:
    o = {"id": "m1", "kind": "mesh", "mesh": {"data": base64.b64encode(data).decode(), "format": fmt},
         "pose": {"position": [3.0, 2.0, 0.0]}}
    o.update(over)
    return o


def _scene_with(*objs) -> dict:
    return {"version": 1, "objects": list(objs), "character": {"position": [0.0, 0.0], "yaw_deg": 0}}


def _submit_and_finish(st, c, body: dict, timeout: float = 60.0):
    """422 at submit, or a job that ends; returns (status code, job record or 422 body)."""
    r = c.post("/v1/jobs", json=body)
    assert r.status_code in (202, 422), r.text
    if r.status_code == 422:
        err = _check_4xx(422, r.content, "submit")
        assert err is None, err
        return 422, r.json()
    rec = st.wait_job(c, r.json()["id"], timeout)
    return 202, rec


def _error_text(code, doc) -> str:
    if code == 422:
        return json.dumps(doc["detail"])
    return doc.get("error") or ""


def test_degenerate_mesh_fails_cleanly(hostile):
    st = hostile
    flat = b"v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"  # all faces zero-area
    no_faces = b"v 0 0 0\nv 1 0 0\nv 0 1 0\n"
    garbage = os.urandom(2048)
    with st.http() as c:
        for data, fmt in ((flat, "obj"), (no_faces, "obj"), (garbage, "glb"), (garbage, "stl")):
            code, doc = _submit_and_finish(st, c, job_body(scene=_scene_with(_mesh_obj(data, fmt))))
            if code == 202:
                assert doc["status"] == "failed" and doc["error"], doc
            text = _error_text(code, doc)
            assert "mesh" in text.lower() or "objects" in text, (fmt, text)


def test_mesh_over_the_face_limit_fails_with_the_limit(hostile):
    st = hostile
    n = 1500  # INTERSCENE_MESH_MAX_FACES=1000 for this server
    verts = "".join(f"v {i * 0.001:.4f} 0 0\nv {i * 0.001:.4f} 0.1 0\nv {i * 0.001:.4f} 0 0.1\n" for i in range(n))
    faces = "".join(f"f {3 * i + 1} {3 * i + 2} {3 * i + 3}\n" for i in range(n))
    with st.http() as c:
        code, doc = _submit_and_finish(st, c, job_body(scene=_scene_with(_mesh_obj((verts + faces).encode()))))
    text = _error_text(code, doc)
    assert (code == 422 or doc["status"] == "failed") and "face" in text.lower(), text


def test_huge_base64_is_refused_naming_the_field(hostile):
    st = hostile
    big = "A" * (1024 * 1024 + 4)  # decodes to 768 KiB of zeros; over the 1 MiB base64 limit
    body = job_body(scene=_scene_with({"id": "m1", "kind": "mesh", "mesh": {"data": big, "format": "glb"},
                                       "pose": {"position": [3.0, 2.0, 0.0]}}))
    t0 = time.monotonic()
    with st.http() as c:
        r = c.post("/v1/jobs", json=body)
    assert r.status_code == 422, r.text
    locs = [e["loc"] for e in r.json()["detail"]]
    assert any("mesh" in loc for loc in locs), locs
    assert time.monotonic() - t0 < 10


def test_deeply_nested_json_is_a_422_not_a_crash(hostile):
    st = hostile
    depth = 100_000
    with st.http() as c:
        for body in ("[" * depth + "]" * depth, '{"a":' * depth + "1" + "}" * depth,
                     json.dumps({**job_body(), "metadata": {}})[:-2] + ', "x": ' + "[" * depth + "]" * depth + "}}"):
            for path in ("/v1/jobs", "/v1/scenes/validate", "/v1/scenes/geometry", "/v1/batches"):
                r = c.post(path, content=body.encode(), headers={"Content-Type": "application/json"})
                assert r.status_code in (413, 422), (path, r.status_code, r.text[:300])
                if r.status_code == 422:
                    assert _check_4xx(422, r.content, path) is None, r.text[:300]
        assert c.get("/healthz").status_code == 200


def _raw_post(port: int, path: str, headers: dict, chunks, read_timeout: float = 10.0) -> tuple[int, float]:
    """Send a request on a raw socket; returns (status, bytes sent in MB)."""
    s = socket.create_connection(("127.0.0.1", port), timeout=read_timeout)
    sent = 0
    try:
        head = f"POST {path} HTTP/1.1\r\nHost: 127.0.0.1\r\n" + "".join(f"{k}: {v}\r\n" for k, v in headers.items())
        s.sendall((head + "\r\n").encode())
        try:
            for ch in chunks:
                s.sendall(ch)
                sent += len(ch)
        except (BrokenPipeError, ConnectionResetError):
            pass  # the server stopped reading: what we want
        data = b""
        try:
            while b"\r\n" not in data:
                got = s.recv(4096)
                if not got:
                    break
                data += got
        except (ConnectionResetError, socket.timeout):
            pass
        status = int(data.split(b" ")[1]) if data.startswith(b"HTTP/") else 0
        return status, sent / 1e6
    finally:
        s.close()


def test_100mb_bodies_get_413_without_being_read_whole(hostile):
    st = hostile
    pid = _server_pid(st)
    port = int(st.base.rsplit(":", 1)[1])
    mb = b"x" * (1024 * 1024)
    rss0 = _rss_kb(pid)
    t0 = time.monotonic()
    # Content-Length says 100 MB: 413 at once, nothing read.
    status, sent = _raw_post(port, "/v1/jobs", {"Content-Type": "application/json", "Content-Length": str(100 * 2**20)},
                             (mb for _ in range(100)))
    assert status == 413, status
    rss1 = _rss_kb(pid)
    # Chunked, no length: 413 once the streamed body passes the 25 MB limit.
    chunked = (b"%x\r\n%s\r\n" % (len(mb), mb) for _ in range(100))
    status2, sent2 = _raw_post(port, "/v1/jobs", {"Content-Type": "application/json",
                                                  "Transfer-Encoding": "chunked"}, chunked)
    rss2 = _rss_kb(pid)
    print("BODY413", json.dumps({"rss0_mb": rss0 / 1024, "after_content_length_mb": rss1 / 1024,
                                 "after_chunked_mb": rss2 / 1024, "sent_cl_mb": sent, "sent_chunked_mb": sent2,
                                 "s": time.monotonic() - t0}))
    assert status2 == 413, status2
    assert rss1 - rss0 < 20 * 1024, (rss0, rss1)  # the 100 MB were never buffered
    assert rss2 - rss0 < 80 * 1024, (rss0, rss2)  # at most the 25 MB limit (+ parser copies)
    with st.http() as c:
        assert c.get("/healthz").status_code == 200


@pytest.mark.parametrize("path", ["../../../../etc/passwd", "/etc/passwd", "a/../../x.obj", "..\\..\\x.obj",
                                  "C:\\windows\\x.obj", "ok\x00.obj", "escape.obj"])
def test_mesh_path_traversal_is_refused(hostile, path):
    st = hostile
    obj = {"id": "m1", "kind": "mesh", "mesh": {"path": path}, "pose": {"position": [3.0, 2.0, 0.0]}}
    with st.http() as c:
        code, doc = _submit_and_finish(st, c, job_body(scene=_scene_with(obj)))
        if code == 202:  # got past the schema (the symlink): the worker must refuse it
            assert doc["status"] == "failed", doc
            assert "root" in doc["error"] or "outside" in doc["error"] or "mesh" in doc["error"], doc["error"]
            assert "root:" not in doc["error"]  # nothing of /etc/passwd leaks into the reason
        r = c.post("/v1/scenes/geometry", json=_scene_with(obj))
        assert r.status_code == 422 and "root:" not in r.text, r.text[:300]


def test_character_inside_a_box_fails_cleanly_never_stuck(hostile):
    st = hostile
    box = {"id": "crate", "kind": "box", "size": [1.0, 1.0, 1.2], "pose": {"position": [0.0, 0.0, 0.0]}}
    with st.http() as c:
        code, doc = _submit_and_finish(st, c, job_body(scene=_scene_with(box)), timeout=60)
    if code == 202:
        assert doc["status"] == "failed" and doc["error"], doc
    else:
        assert "objects" in json.dumps(doc["detail"]) or "character" in json.dumps(doc["detail"]), doc


def test_wall_clock_limit_fails_the_job_with_a_partial_clip(hostile):
    """INTERSCENE_JOB_WALL_CLOCK_S=2 for this stack; 64 minutes of idle (~115,000 control
    steps) is far longer on any machine."""
    st = hostile
    with st.http() as c:
        r = c.post("/v1/jobs", json=job_body({"actions": [{"do": "idle", "seconds": 60.0}] * 64}))
        assert r.status_code == 202, r.text
        rec = st.wait_job(c, r.json()["id"], 60)
        assert rec["status"] == "failed" and "wall-clock" in rec["error"], rec
        clip = c.get(f"/v1/jobs/{rec['id']}/clip")
        assert clip.status_code == 200 and clip.headers.get("x-clip-partial") == "true"


def test_inf_in_the_state_fails_with_the_reason_and_a_finite_partial_clip(hold_models):
    from simulation.clip import Clip
    from services.schemas import Instruction, JobOptions, Scene
    from worker import pipeline as PL
    from worker.policy import PolicySet

    ps = PolicySet.load(hold_models)

    def inject(k, data):
        if k == 10:
            data.qpos[2] = np.inf

    res = PL.run_job(Scene.model_validate(SCENE), Instruction.model_validate({"actions": [{"do": "idle", "seconds": 3}]}),
                     JobOptions(), None, None, policies=ps, hooks={"before_step": inject})
    assert res.error is not None and "diverged" in res.error, res.error
    clip = Clip.from_npz_bytes(res.files["npz"])
    assert 0 < clip.num_frames <= 12 and np.isfinite(clip.qpos).all()
