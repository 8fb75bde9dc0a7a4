"""Exports of jobs run by a real worker: the worker stores the job's scene beside its
clip, so a GLB or MP4 fetched from the API later has the furniture in it; and an
MP4 being made does not hold up the API's other requests."""
from __future__ import annotations

import json
import threading
import time
from pathlib import Path

import pytest

from pipeline_stack import SCENE, start_stack  # noqa: F401
from conftest import REPO

SIT = {"actions": [{"do": "sit", "object": "chair1"}]}


@pytest.fixture(scope="module")
def stack(redis_url, tmp_path_factory):
    if not (REPO / "models" / "sit.onnx").exists():
        pytest.skip("models/sit.onnx is not there")
    with start_stack(redis_url, tmp_path_factory.mktemp("export-jobs"), REPO / "models") as s:
        yield s


def _wait(http, job_id: str, timeout: float = 120.0) -> dict:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        rec = http.get(f"/v1/jobs/{job_id}").json()
        if rec["status"] in ("succeeded", "failed", "canceled"):
            return rec
        time.sleep(0.2)
    raise AssertionError(f"job {job_id} did not finish: {rec}")


def test_a_sit_job_s_glb_has_the_chair_and_an_mp4_does_not_block_status_reads(stack):
    from services.exports.gltf import read_glb

    with stack.http(timeout=120.0) as http:
        r = http.post("/v1/jobs", json={"scene": SCENE, "instruction": SIT, "options": {"seed": 0}})
        assert r.status_code == 202, r.text
        job_id = r.json()["id"]
        rec = _wait(http, job_id)
        assert rec["status"] == "succeeded", rec
        glb = http.get(f"/v1/jobs/{job_id}/clip?format=glb")
        assert glb.status_code == 200 and glb.headers["x-export-scene"] == "included"
        doc, _ = read_glb(glb.content)
        assert "chair1" in {n.get("name") for n in doc["nodes"]}

        # While the MP4 is made, status reads keep being answered quickly.
        got = {}
        render = threading.Thread(target=lambda: got.update(r=http.get(f"/v1/jobs/{job_id}/clip?format=mp4")))
        render.start()
        times = []
        with stack.http() as other:
            time.sleep(0.3)
            while render.is_alive() and len(times) < 200:
                t0 = time.perf_counter()
                assert other.get(f"/v1/jobs/{job_id}").status_code == 200
                times.append(time.perf_counter() - t0)
                time.sleep(0.02)
        render.join(120)
        assert got["r"].status_code == 200 and got["r"].headers["content-type"] == "video/mp4"
        assert got["r"].headers["x-export-scene"] == "included"
        assert len(times) >= 3, "the MP4 was made too fast to time anything beside it"
        times.sort()
        assert times[len(times) // 2] < 0.05 and times[int(0.9 * (len(times) - 1))] < 0.1, times


def test_exports_asked_for_at_submit_are_made_by_the_worker(stack):
    """options.formats with glb and bvh: the worker stores them beside the clip, so the
    API serves the stored files (no conversion in the API process)."""
    from services.exports.gltf import read_glb

    with stack.http(timeout=120.0) as http:
        r = http.post("/v1/jobs", json={"scene": SCENE, "instruction": SIT,
                                        "options": {"seed": 1, "formats": ["npz", "glb", "bvh"]}})
        assert r.status_code == 202, r.text
        job_id = r.json()["id"]
        rec = _wait(http, job_id)
        assert rec["status"] == "succeeded", rec
        stored = {p.name: p for p in (Path(stack.env["INTERSCENE_STORAGE_DIR"])).rglob("clip.*")
                  if job_id in p.parts}
        assert {"clip.npz", "clip.glb", "clip.bvh"} <= set(stored), sorted(stored)  # before any GET of them
        made = stored["clip.glb"].stat().st_mtime_ns
        glb = http.get(f"/v1/jobs/{job_id}/clip?format=glb")
        assert glb.status_code == 200 and glb.headers["x-export-scene"] == "included"
        assert glb.content == stored["clip.glb"].read_bytes()
        assert stored["clip.glb"].stat().st_mtime_ns == made  # served as stored, not converted again
        doc, _ = read_glb(glb.content)
        assert "chair1" in {n.get("name") for n in doc["nodes"]}
        assert http.get(f"/v1/jobs/{job_id}/clip?format=bvh").text.startswith("HIERARCHY")


def test_an_export_alone_keeps_the_clip_too(stack):
    with stack.http(timeout=120.0) as http:
        r = http.post("/v1/jobs", json={"scene": SCENE, "instruction": SIT,
                                        "options": {"seed": 2, "formats": ["bvh"]}})
        assert r.status_code == 202, r.text
        rec = _wait(http, r.json()["id"])
        assert rec["status"] == "succeeded", rec
        assert http.get(f"/v1/jobs/{rec['id']}/clip?format=npz").status_code == 200
