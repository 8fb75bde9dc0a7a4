"""Loopback helpers the service benchmarks share: a free port, waiting for a port or
an HTTP endpoint to come up, a JSON request, waiting for a job to finish."""
from __future__ import annotations

import json
import socket
import subprocess
import time
import urllib.request


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_port(port: int, timeout: float = 30.0, proc: subprocess.Popen | None = None) -> None:
    """Until 127.0.0.1:port accepts a connection; fails early if `proc` exits."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if proc is not None and proc.poll() is not None:
            raise RuntimeError(f"process exited early ({proc.returncode})")
        try:
            with socket.create_connection(("127.0.0.1", port), timeout=0.2):
                return
        except OSError:
            time.sleep(0.05)
    raise RuntimeError(f"port {port} not open after {timeout} s")


def wait_http(url: str, timeout: float = 30.0) -> None:
    """Until `url` answers 200."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        try:
            with urllib.request.urlopen(url, timeout=1) as r:
                if r.status == 200:
                    return
        except OSError:
            time.sleep(0.1)
    raise RuntimeError(f"{url} not up after {timeout} s")


def http_json(method: str, url: str, body: dict | None = None, timeout: float = 60.0) -> dict:
    """One JSON request; the decoded JSON answer."""
    data = json.dumps(body).encode() if body is not None else None
    req = urllib.request.Request(url, data=data, method=method, headers={"Content-Type": "application/json"})
    with urllib.request.urlopen(req, timeout=timeout) as r:
        return json.loads(r.read())


def wait_job(base: str, job_id: str, timeout: float = 300.0, why=lambda: "") -> dict:
    """Until job `job_id` has succeeded; its record. Raises when it fails, is canceled
    or is still going after `timeout` s, with `why()` (e.g. a worker's log) appended."""
    deadline = time.monotonic() + timeout
    while True:
        rec = http_json("GET", f"{base}/v1/jobs/{job_id}", timeout=10)
        if rec["status"] == "succeeded":
            return rec
        if rec["status"] in ("failed", "canceled") or time.monotonic() > deadline:
            raise RuntimeError(f"job {job_id} ended {rec['status']}: {why()}")
        time.sleep(0.5)
