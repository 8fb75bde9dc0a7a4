"""A whole stack for the pipeline-integration tests (batches, webhooks, quotas, the
client, S3): `interscene serve` + `interscene worker` processes on the session's
real Redis, started once per test module (they are the slow part), each module with
its own key prefix, storage and mesh cache.

The workers run the real pipeline (MuJoCo, onnxruntime) with the stand-in policy of
worker.stub_policy, which holds the standing pose: `idle` jobs succeed whatever the
state of the policy in training, so the tests check lifecycle facts, not motion.
"""
from __future__ import annotations

import contextlib
import http.server
import json
import socket
import threading
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path

import httpx
import pytest

from conftest import Procs, REPO

FAST = {"INTERSCENE_CLAIM_MIN_IDLE_MS": "2000", "INTERSCENE_HEARTBEAT_S": "0.5", "INTERSCENE_BLOCK_MS": "200",
        "INTERSCENE_WEBHOOK_POLL_S": "0.1"}

CHAIR = {"id": "chair1", "kind": "chair", "pose": {"position": [2.5, 0.0, 0.0], "yaw_deg": 180}}
SCENE = {"version": 1, "objects": [CHAIR], "character": {"position": [0.0, 0.0], "yaw_deg": 0}}
IDLE = {"actions": [{"do": "idle", "seconds": 1.0}]}
LIVING_ROOM = json.loads((REPO / "examples" / "living_room" / "scene.json").read_text())


def job_body(instruction=None, **over) -> dict:
    b = {"scene": SCENE, "instruction": instruction or IDLE, "options": {"seed": 0}}
    b.update(over)
    return b


@pytest.fixture(scope="session")
def hold_models(tmp_path_factory) -> Path:
    pytest.importorskip("onnx")
    from worker.stub_policy import write_hold_policy

    return write_hold_policy(tmp_path_factory.mktemp("hold-policy"))


@dataclass
class Stack:
    env: dict
    procs: Procs
    base: str
    tmp: Path
    workers: list = field(default_factory=list)

    def http(self, key: str | None = None, timeout: float = 10.0) -> httpx.Client:
        headers = {"Authorization": f"Bearer {key}"} if key else {}
        return httpx.Client(base_url=self.base, timeout=timeout, headers=headers)

    def worker(self, name: str, extra_env: dict | None = None):
        w = self.procs.worker(name, extra_env={**FAST, **(extra_env or {})})
        self.workers.append(w)
        return w

    def wait(self, fn, timeout: float, what: str):
        """Poll fn() until it returns something truthy; fail with the logs."""
        deadline = time.monotonic() + timeout
        last = None
        while time.monotonic() < deadline:
            last = fn()
            if last:
                return last
            time.sleep(0.1)
        pytest.fail(f"timed out after {timeout} s waiting for {what}; last: {last}\n{self.procs.logs()}")

    def job(self, c: httpx.Client, job_id: str) -> dict:
        return c.get(f"/v1/jobs/{job_id}").json()

    def wait_job(self, c: httpx.Client, job_id: str, timeout: float = 60.0) -> dict:
        return self.wait(lambda: (lambda r: r if r.get("status") in ("succeeded", "failed", "canceled") else None)(
            self.job(c, job_id)), timeout, f"job {job_id} to finish")


@contextlib.contextmanager
def start_stack(redis_url: str, tmp: Path, models: Path, env: dict | None = None, workers: int = 1,
                worker_env: dict | None = None, serve: bool = True):
    """Environment applied to this process (settings reset) and to the children."""
    from services.config import reset_settings

    base_env = {
        "REDIS_URL": redis_url,
        "INTERSCENE_KEY_PREFIX": f"t{uuid.uuid4().hex[:10]}",
        "INTERSCENE_STORAGE_DIR": str(tmp / "results"),
        "INTERSCENE_CACHE_DIR": str(tmp / "cache"),
        "INTERSCENE_MODELS_DIR": str(models),
        "INTERSCENE_ACCESS_LOG": "0",
        **FAST,
        **(env or {}),
    }
    mp = pytest.MonkeyPatch()
    for k, v in base_env.items():
        mp.setenv(k, v)
    if "INTERSCENE_API_KEYS" not in base_env:
        mp.delenv("INTERSCENE_API_KEYS", raising=False)
    reset_settings()
    procs = Procs(base_env, tmp)
    try:
        st = Stack(base_env, procs, "", tmp)
        for i in range(workers):  # first: their start-up overlaps the server's
            st.worker(f"w{i + 1}", worker_env)
        st.base = procs.serve() if serve else ""
        yield st
    finally:
        procs.close()
        mp.undo()
        reset_settings()


# ---------------------------------------------------------------------------
# A webhook receiver on loopback
# ---------------------------------------------------------------------------


@dataclass
class Hit:
    path: str
    headers: dict
    body: bytes
    at: float


class Receiver:
    """http.server on 127.0.0.1 in a thread. `fail_first` answers that many POSTs
    (per path) with 500 before answering 200."""

    def __init__(self, fail_first: int = 0):
        self.hits: list[Hit] = []
        self.fail_first = fail_first
        self._lock = threading.Lock()
        recv = self

        class H(http.server.BaseHTTPRequestHandler):
            def do_POST(self):
                n = int(self.headers.get("Content-Length") or 0)
                body = self.rfile.read(n)
                with recv._lock:
                    recv.hits.append(Hit(self.path, {k.lower(): v for k, v in self.headers.items()}, body,
                                         time.monotonic()))
                    seen = sum(1 for h in recv.hits if h.path == self.path)
                code = 500 if seen <= recv.fail_first else 200
                self.send_response(code)
                self.send_header("Content-Length", "0")
                self.end_headers()

            def log_message(self, *a):
                pass

        self.server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), H)
        self.port = self.server.server_address[1]
        self.thread = threading.Thread(target=self.server.serve_forever, daemon=True)

    def url(self, path: str = "/hook") -> str:
        return f"http://127.0.0.1:{self.port}{path}"

    def for_path(self, path: str) -> list[Hit]:
        with self._lock:
            return [h for h in self.hits if h.path == path]

    def __enter__(self) -> "Receiver":
        self.thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self.server.shutdown()
        self.server.server_close()


def closed_port() -> int:
    """A loopback port nothing listens on."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


__all__ = ["FAST", "SCENE", "IDLE", "CHAIR", "LIVING_ROOM", "job_body", "hold_models", "Stack", "start_stack",
           "Receiver", "Hit", "closed_port"]
