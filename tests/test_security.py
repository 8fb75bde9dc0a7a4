"""Security checks against a real `interscene serve` with API keys on.

- keys compared in constant time (api.auth.check_key: hmac.compare_digest, every key
  compared, no early exit), wrong / truncated / extended / empty keys are 401;
- keys never logged: access log and DEBUG logging on, keys sent in the header, the
  `?key=` parameter and the cookie; none of them appears in the server's output;
- rotation without restart: INTERSCENE_API_KEYS_FILE re-read on change;
- the preview's data endpoints (character, examples, geometry, job events) and the
  clip downloads need the key like the rest (the /preview page itself is a static
  shell without data, public by design: api/preview.py);
- CORS closed: no Access-Control-Allow-Origin for a foreign Origin (simple request
  and preflight);
- nothing outside its storage root: traversal in job ids, clip formats and preview
  asset names is a 404/422, never a file from elsewhere.
"""
from __future__ import annotations

import hmac
import inspect
import os
import time

import httpx
import pytest

from pipeline_stack import hold_models, job_body, start_stack  # noqa: F401  (fixture)

KEY_A = "sk-test-AAAAAAAAAAAAAAAAAAAAAAAAAAAAAAAA"
KEY_B = "sk-test-BBBBBBBBBBBBBBBBBBBBBBBBBBBBBBBB"
KEY_C = "sk-test-CCCCCCCCCCCCCCCCCCCCCCCCCCCCCCCC"  # rotated in via the file


@pytest.fixture(scope="module")
def secured(redis_url, tmp_path_factory, hold_models):
    tmp = tmp_path_factory.mktemp("secured")
    keys_file = tmp / "keys.txt"
    keys_file.write_text("# rotated keys\n" + KEY_B + "\n")
    env = {"INTERSCENE_API_KEYS": KEY_A, "INTERSCENE_API_KEYS_FILE": str(keys_file),
           "INTERSCENE_ACCESS_LOG": "1", "INTERSCENE_LOG_LEVEL": "DEBUG"}
    with start_stack(redis_url, tmp, hold_models, env=env, workers=1) as st:
        st.keys_file = keys_file
        yield st


def test_check_key_is_constant_time_by_construction(monkeypatch):
    from api import auth

    src = inspect.getsource(auth.check_key)
    assert "compare_digest" in src and "return ok" in src and "break" not in src
    calls = []
    real = hmac.compare_digest
    monkeypatch.setattr(auth.hmac, "compare_digest", lambda a, b: calls.append(1) or real(a, b))
    keys = ("k1-xxxxxxxx", "k2-xxxxxxxx", "k3-xxxxxxxx")
    assert auth.check_key("k1-xxxxxxxx", keys) and len(calls) == 3  # a match does not stop the loop
    calls.clear()
    assert not auth.check_key("nope", keys) and len(calls) == 3


@pytest.mark.parametrize("header", [None, "", "Bearer", f"Bearer {KEY_A[:-1]}", f"Bearer {KEY_A}x",
                                    f"Bearer {KEY_A.lower()}", f"Basic {KEY_A}", KEY_A, f"Bearer  {KEY_A[1:]}",
                                    "Bearer sk-test-" + "A" * 1000])
def test_wrong_keys_are_401(secured, header):
    h = {} if header is None else {"Authorization": header}
    with httpx.Client(base_url=secured.base, timeout=10) as c:
        for method, path in (("GET", "/v1/jobs"), ("POST", "/v1/jobs"), ("GET", "/metrics"),
                             ("GET", "/v1/usage"), ("GET", "/v1/character"), ("GET", "/v1/examples")):
            r = c.request(method, path, headers=h, json=job_body() if method == "POST" else None)
            assert r.status_code == 401, (method, path, header, r.status_code)
            assert r.headers.get("www-authenticate") == "Bearer"
            assert KEY_A not in r.text


def test_right_keys_pass(secured):
    for key in (KEY_A, KEY_B):
        with secured.http(key) as c:
            assert c.get("/v1/jobs").status_code == 200
            assert c.get("/v1/character").status_code == 200


def test_downloads_and_preview_data_need_the_key(secured):
    st = secured
    with st.http(KEY_A, timeout=30) as c:
        job_id = c.post("/v1/jobs", json=job_body()).json()["id"]
        rec = st.wait_job(c, job_id, 90)
        assert rec["status"] == "succeeded", rec
        assert c.get(f"/v1/jobs/{job_id}/clip").status_code == 200
    with httpx.Client(base_url=st.base, timeout=10) as anon:
        for fmt in ("npz", "json", "bvh", "glb"):
            assert anon.get(f"/v1/jobs/{job_id}/clip", params={"format": fmt}).status_code == 401
        assert anon.get(f"/v1/jobs/{job_id}").status_code == 401
        assert anon.get(f"/v1/jobs/{job_id}/events").status_code == 401
        assert anon.get(f"/v1/jobs/{job_id}/events", params={"key": "wrong"}).status_code == 401
        assert anon.get(f"/v1/jobs/{job_id}/events", cookies={"interscene_key": "wrong"}).status_code == 401
        assert anon.post("/v1/scenes/geometry", json={"objects": [], "character": {"position": [0, 0]}}
                         ).status_code == 401
        # The events stream with the right key as query parameter / cookie works (job finished: it ends).
        r = anon.get(f"/v1/jobs/{job_id}/events", params={"key": KEY_A})
        assert r.status_code == 200 and "succeeded" in r.text
        r = anon.get(f"/v1/jobs/{job_id}/events", cookies={"interscene_key": KEY_B})
        assert r.status_code == 200


def test_keys_never_logged(secured):
    st = secured
    with httpx.Client(base_url=st.base, timeout=10) as c:
        c.get("/v1/jobs", headers={"Authorization": f"Bearer {KEY_A}"})
        c.get("/v1/jobs", headers={"Authorization": f"Bearer {KEY_A}zz"})  # a wrong key
        c.get("/v1/jobs/0123456789abcdef01234567/events", params={"key": KEY_B})
        c.get("/v1/jobs/0123456789abcdef01234567/events", params={"key": KEY_B + "zz"})
        c.get("/v1/jobs/0123456789abcdef01234567/events", cookies={"interscene_key": KEY_A})
        c.post("/v1/jobs", content=b"{not json", headers={"Authorization": f"Bearer {KEY_A}"})
    time.sleep(0.5)
    logs = "".join(p.read_text(errors="replace") for p in st.tmp.glob("serve-*.log"))
    assert "GET /v1/jobs" in logs  # the access log is on: the check below means something
    for secret in (KEY_A, KEY_B, KEY_A[8:24], KEY_B[8:24]):
        assert secret not in logs, f"an API key appears in the server log"
    assert "key=***" in logs


def test_keys_rotate_without_restart(secured):
    st = secured
    with httpx.Client(base_url=st.base, timeout=10) as c:
        def status(key):
            return c.get("/v1/jobs", headers={"Authorization": f"Bearer {key}"}).status_code

        assert status(KEY_B) == 200 and status(KEY_C) == 401
        tmp = st.keys_file.with_suffix(".new")
        tmp.write_text(KEY_C + "\n")
        os.replace(tmp, st.keys_file)  # atomic swap, as a secrets manager would do
        assert status(KEY_C) == 200 and status(KEY_B) == 401
        assert status(KEY_A) == 200  # the environment's keys stay
        # An unreadable file keeps the last keys (no lock-out, no re-admitting old ones).
        st.keys_file.unlink()
        assert status(KEY_C) == 200 and status(KEY_B) == 401
        st.keys_file.write_text(f"{KEY_B}, {KEY_C}\n")
        assert status(KEY_B) == 200 and status(KEY_C) == 200


def test_cors_closed_by_default(secured):
    with secured.http(KEY_A) as c:
        evil = {"Origin": "http://evil.example"}
        r = c.get("/v1/jobs", headers=evil)
        assert "access-control-allow-origin" not in r.headers
        r = c.options("/v1/jobs", headers={**evil, "Access-Control-Request-Method": "POST",
                                           "Access-Control-Request-Headers": "authorization"})
        assert "access-control-allow-origin" not in r.headers and r.status_code in (401, 405)
        r = c.get("/healthz", headers=evil)
        assert "access-control-allow-origin" not in r.headers


@pytest.mark.parametrize("path", [
    "/v1/jobs/..%2F..%2F..%2Fetc%2Fpasswd/clip", "/v1/jobs/../../etc/passwd/clip",
    "/v1/jobs/%2e%2e%2f%2e%2e%2fetc/clip", "/v1/jobs/0123456789abcdef01234567/clip?format=..%2F..%2Fetc%2Fpasswd",
    "/v1/jobs/0123456789abcdef01234567%2F..%2F..%2F/clip", "/preview/..%2F..%2Fpyproject.toml",
    "/preview/%2e%2e/%2e%2e/etc/passwd", "/preview/....//....//etc/passwd", "/preview/assets/..%2F..%2F..%2Fapi%2Fauth.py",
    "/preview//etc/passwd", "/preview/%00index.html",
])
def test_nothing_outside_the_storage_root(secured, path):
    with secured.http(KEY_A) as c:
        r = c.get(path)
        assert r.status_code in (404, 405, 422), (path, r.status_code, r.text[:200])
        assert "root:" not in r.text and "import" not in r.text and "[project]" not in r.text
