"""Shared fixtures: a real redis-server per session, and `interscene serve` /
`interscene worker` subprocesses pointed at it.

Each test gets its own key prefix (INTERSCENE_KEY_PREFIX) and storage folder, so
tests share one Redis without seeing each other's jobs.
"""
from __future__ import annotations

import os
import shutil
import signal
import socket
import subprocess
import sys
import time
import uuid
from pathlib import Path

import pytest

import simulation  # noqa: F401  (MuJoCo's OpenGL backend, EGL, chosen before a test module imports mujoco)

REPO = Path(__file__).resolve().parents[1]
REDIS_SERVER = shutil.which("redis-server") or "/usr/bin/redis-server"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_port(port: int, proc: subprocess.Popen, timeout: float, what: str) -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(f"{what} exited early with code {proc.returncode}")
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=0.2):
                return
        except OSError:
            time.sleep(0.05)
    raise RuntimeError(f"{what} did not open port {port} within {timeout} s")


def stop_process(proc: subprocess.Popen, sig: int = signal.SIGTERM, timeout: float = 10.0) -> None:
    if proc.poll() is not None:
        return
    proc.send_signal(sig)
    try:
        proc.wait(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait(timeout=5)


@pytest.fixture(scope="session")
def redis_url(tmp_path_factory):
    if not os.path.exists(REDIS_SERVER):
        pytest.skip("redis-server is not installed")
    port = free_port()
    d = tmp_path_factory.mktemp("redis")
    proc = subprocess.Popen(
        [REDIS_SERVER, "--port", str(port), "--bind", "127.0.0.1", "--save", "", "--appendonly", "no",
         "--dir", str(d)],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        _wait_port(port, proc, 10.0, "redis-server")
        yield f"redis://127.0.0.1:{port}/0"
    finally:
        stop_process(proc, signal.SIGTERM, 5)


@pytest.fixture
def service_env(redis_url, tmp_path, monkeypatch):
    """Environment for one test: own key prefix and storage dir. Applied to this
    process too (settings cache reset), and handed to subprocesses."""
    from services.config import reset_settings

    env = {
        "REDIS_URL": redis_url,
        "INTERSCENE_KEY_PREFIX": f"t{uuid.uuid4().hex[:10]}",
        "INTERSCENE_STORAGE_DIR": str(tmp_path / "results"),
    }
    for k, v in env.items():
        monkeypatch.setenv(k, v)
    monkeypatch.delenv("INTERSCENE_API_KEYS", raising=False)
    reset_settings()
    yield env
    reset_settings()


def _child_env(env: dict, extra: dict | None) -> dict:
    e = dict(os.environ)
    e.update(env)
    e.update(extra or {})
    e.setdefault("PYTHONUNBUFFERED", "1")
    # Keep numerical libraries to one thread: the machine is shared.
    for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        e.setdefault(k, "1")
    return e


def _cli() -> list[str]:
    return [sys.executable, "-m", "interscene.cli"]


class Procs:
    """Starts `interscene` subprocesses and makes sure they are gone afterwards."""

    def __init__(self, env: dict, tmp_path: Path):
        self.env = env
        self.tmp = tmp_path
        self.procs: list[subprocess.Popen] = []

    def serve(self, extra_env: dict | None = None) -> str:
        port = free_port()
        log = open(self.tmp / f"serve-{port}.log", "wb")
        p = subprocess.Popen(_cli() + ["serve", "--host", "127.0.0.1", "--port", str(port)],
                             cwd=REPO, env=_child_env(self.env, extra_env), stdout=log,
                             stderr=subprocess.STDOUT)
        self.procs.append(p)
        _wait_port(port, p, 30.0, "interscene serve")
        return f"http://127.0.0.1:{port}"

    def worker(self, name: str | None = None, max_jobs: int | None = None,
               extra_env: dict | None = None) -> subprocess.Popen:
        args = _cli() + ["worker"]
        if name:
            args += ["--name", name]
        if max_jobs is not None:
            args += ["--max-jobs", str(max_jobs)]
        log = open(self.tmp / f"worker-{name or len(self.procs)}.log", "wb")
        p = subprocess.Popen(args, cwd=REPO, env=_child_env(self.env, extra_env), stdout=log,
                             stderr=subprocess.STDOUT)
        self.procs.append(p)
        return p

    def logs(self) -> str:
        out = []
        for f in sorted(self.tmp.glob("*.log")):
            out.append(f"--- {f.name}\n{f.read_text(errors='replace')[-4000:]}")
        return "\n".join(out)

    def close(self) -> None:
        for p in self.procs:
            stop_process(p, signal.SIGTERM, 10)


@pytest.fixture
def procs(service_env, tmp_path):
    p = Procs(service_env, tmp_path)
    try:
        yield p
    finally:
        p.close()


@pytest.fixture
def queue(service_env):
    from services.queue import JobQueue

    q = JobQueue()
    q.ensure_group()
    yield q
    q.close()


@pytest.fixture
def mesh_dirs(tmp_path, monkeypatch):
    """A fresh mesh root and hull cache for one test, the default mesh limits, and
    empty in-process mesh and seat memos."""
    from simulation import meshes

    root = tmp_path / "meshes"
    root.mkdir()
    monkeypatch.setenv("INTERSCENE_MESH_ROOT", str(root))
    monkeypatch.setenv("INTERSCENE_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv("INTERSCENE_MESH_MAX_BYTES", raising=False)
    monkeypatch.delenv("INTERSCENE_MESH_MAX_FACES", raising=False)
    meshes._LOADED.clear()
    meshes._SEATS.clear()
    return root


@pytest.fixture
def client(service_env):
    """The API in-process (FastAPI's TestClient) on this test's Redis prefix and storage."""
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        from fastapi.testclient import TestClient

    from api.app import create_app

    with TestClient(create_app(), raise_server_exceptions=False) as c:
        yield c


@pytest.fixture(scope="module")
def follow_policies():
    """The shipped policies of INTERSCENE_MODELS_DIR (default models/), with follow in them."""
    from worker.policy import PolicySet

    models = Path(os.environ.get("INTERSCENE_MODELS_DIR", REPO / "models"))
    if not (models / "follow.onnx").is_file():
        pytest.skip(f"{models}/follow.onnx is not there yet")
    ps = PolicySet.load(models)
    if "follow" not in ps:
        pytest.skip(f"{models}/manifest.json has no follow policy yet")
    return ps
