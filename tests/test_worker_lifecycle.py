"""End to end with real processes: `interscene serve` + `interscene worker` on a
real Redis, running the real pipeline (`worker.pipeline.run_job`, or whatever
INTERSCENE_PIPELINE names in the environment).

HTTP submit -> worker -> succeeded with a downloadable clip; a worker SIGKILLed
mid-job -> another worker finishes it with exactly one stored result; cancel of
a running job; idempotent submit; retries exhausted -> failed; SIGTERM puts the
running job back in the queue.
"""
from __future__ import annotations

import importlib.util
import io
import json
import os
import signal
import time

import httpx
import numpy as np
import pytest

from services.config import get_settings

_PIPELINE = os.environ.get("INTERSCENE_PIPELINE", "worker.pipeline:run_job")
if _PIPELINE.startswith("worker.pipeline:") and importlib.util.find_spec("worker.pipeline") is None:
    pytest.skip("worker.pipeline is not there yet", allow_module_level=True)

# Short timings so a dead worker's job is taken over in seconds, not the default 20 s.
FAST = {"INTERSCENE_CLAIM_MIN_IDLE_MS": "3000", "INTERSCENE_HEARTBEAT_S": "0.5", "INTERSCENE_BLOCK_MS": "300"}

CHAIR = {"id": "chair1", "kind": "chair", "pose": {"position": [2.5, 0.0, 0.0], "yaw_deg": 180}}


def job_body(actions, **over):
    b = {"scene": {"version": 1, "objects": [CHAIR], "character": {"position": [0.0, 0.0], "yaw_deg": 0}},
         "instruction": {"actions": actions}, "options": {"seed": 0}}
    b.update(over)
    return b


SHORT = [{"do": "idle", "seconds": 1.0}]
# Long enough to act on while it runs (9 simulated minutes; the simulation runs
# many times faster than real time, so this is seconds of wall time).
LONG = [{"do": "idle", "seconds": 60.0}] * 9


@pytest.fixture(scope="module", autouse=True)
def hold_policy_models(tmp_path_factory):
    """These tests are about the queue's lifecycle, not the motion: workers run the
    real pipeline with worker.stub_policy's stand-in (a real ONNX policy that holds
    the standing pose), so idle jobs run to completion whatever the state of the
    trained policies. The environment is inherited by the worker processes."""
    pytest.importorskip("onnx")
    from worker.stub_policy import write_hold_policy

    models = write_hold_policy(tmp_path_factory.mktemp("hold-policy"))
    old = os.environ.get("INTERSCENE_MODELS_DIR")
    os.environ["INTERSCENE_MODELS_DIR"] = str(models)
    yield models
    if old is None:
        os.environ.pop("INTERSCENE_MODELS_DIR", None)
    else:
        os.environ["INTERSCENE_MODELS_DIR"] = old


class Probe:
    ok: bool = True  # the short job simulates to the end (policies good enough)
    reason: str | None = None


@pytest.fixture(scope="module")
def sim(hold_policy_models):
    """Run the short job once in-process with the configured pipeline.

    - a missing trained policy (InputError naming a policy): skip the module, the
      server cannot do these jobs yet;
    - the simulation ends early (the character fell: policy not trained enough):
      the tests check the failed-with-partial-clip path instead of success, and
      the ones that must act on a job while it runs are skipped;
    - anything else wrong is a failure.
    """
    from services.errors import InputError
    from services.schemas import parse_job_request
    from worker.main import load_pipeline

    run_job = load_pipeline(_PIPELINE)
    req = parse_job_request(job_body(SHORT))
    try:
        result = run_job(req.scene, req.instruction, req.options, lambda p: None, lambda: False)
    except InputError as exc:
        if "policy" in exc.msg:
            pytest.skip(f"the pipeline cannot run the test jobs yet: {exc}")
        raise
    probe = Probe()
    probe.ok, probe.reason = result.error is None, result.error
    return probe


def needs_a_job_that_keeps_running(sim):
    if not sim.ok:
        pytest.skip(f"the policy does not keep the character up yet ({sim.reason}); "
                    "no job runs long enough to act on mid-run")


def wait_for(client: httpx.Client, job_id: str, pred, timeout: float, procs, what: str) -> dict:
    deadline = time.monotonic() + timeout
    rec = None
    while time.monotonic() < deadline:
        rec = client.get(f"/v1/jobs/{job_id}").json()
        if pred(rec):
            return rec
        time.sleep(0.1)
    pytest.fail(f"timed out waiting for {what}; last record {rec}\n{procs.logs()}")


def raw_record(job_id: str) -> dict:
    from services.queue import JobQueue

    q = JobQueue()
    try:
        return q.get_raw(job_id)
    finally:
        q.close()


def stored_files(job_id: str) -> list[str]:
    from services.storage import LocalStorage

    return LocalStorage(get_settings().storage_dir).list(job_id)


def finished(rec) -> bool:
    return rec["status"] in ("succeeded", "failed", "canceled")


def expected_end(sim) -> str:
    return "succeeded" if sim.ok else "failed"


def test_submit_runs_to_succeeded_with_a_clip(procs, sim):
    base = procs.serve()
    procs.worker("w1", extra_env=FAST)
    with httpx.Client(base_url=base, timeout=10) as c:
        r = c.post("/v1/jobs", json=job_body(SHORT))
        assert r.status_code == 202, r.text
        job_id = r.json()["id"]
        rec = wait_for(c, job_id, finished, 120, procs, "the job to finish")
        assert rec["status"] == expected_end(sim), (rec, procs.logs())
        assert rec["attempts"] == 1 and isinstance(rec["metrics"], dict)
        if sim.ok:
            assert rec["progress"] == 1.0 and rec["error"] is None
        else:  # the simulation's own reason, and the partial clip is kept
            assert rec["error"] and rec["error"].split(" at ")[0] == sim.reason.split(" at ")[0]
        assert set(rec["formats"]) >= {"npz", "json"}
        npz = c.get(f"/v1/jobs/{job_id}/clip", params={"format": "npz"})
        assert npz.status_code == 200
        assert npz.headers.get("x-clip-partial") == (None if sim.ok else "true")
        with np.load(io.BytesIO(npz.content)) as data:
            assert len(data.files) > 0
        js = c.get(f"/v1/jobs/{job_id}/clip", params={"format": "json"})
        assert js.status_code == 200 and json.loads(js.content)


def _kill_mid_job(procs, sim, extra_env: dict, takeover_s: float):
    needs_a_job_that_keeps_running(sim)
    base = procs.serve()
    a = procs.worker("victim", extra_env=extra_env)
    with httpx.Client(base_url=base, timeout=10) as c:
        job_id = c.post("/v1/jobs", json=job_body(LONG)).json()["id"]
        wait_for(c, job_id, lambda r: r["status"] == "running", 60, procs, "the job to start")
        time.sleep(0.5)  # well inside the pipeline now
        assert raw_record(job_id).get("worker") == "victim"
        a.send_signal(signal.SIGKILL)
        a.wait(10)
        t_kill = time.monotonic()
        procs.worker("rescuer", extra_env=extra_env)
        wait_for(c, job_id, lambda r: raw_record(job_id).get("worker") == "rescuer", takeover_s, procs,
                 "another worker to take the job over")
        assert time.monotonic() - t_kill < 60
        rec = wait_for(c, job_id, finished, 300, procs, "the job to finish")
        assert rec["status"] == "succeeded", (rec, procs.logs())
        assert rec["attempts"] == 2
        files = stored_files(job_id)
        prefixes = {f.split("/")[0] for f in files}
        # exactly one result: its clip formats and the scene beside them
        assert len(prefixes) == 1 and len(files) == len(rec["formats"]) + 1, files
        assert c.get(f"/v1/jobs/{job_id}/clip").status_code == 200
        metrics = c.get("/metrics").text
        assert 'interscene_jobs_finished_total{status="succeeded"} 1.0' in metrics


@pytest.mark.slow
def test_sigkilled_worker_job_is_finished_by_another(procs, sim):
    _kill_mid_job(procs, sim, {"INTERSCENE_BLOCK_MS": "500"}, takeover_s=60)  # default 20 s idle limit


@pytest.mark.slow
def test_sigkilled_worker_job_is_finished_by_another_fast_timings(procs, sim):
    _kill_mid_job(procs, sim, FAST, takeover_s=20)


def test_cancel_running_job(procs, sim):
    needs_a_job_that_keeps_running(sim)
    base = procs.serve()
    procs.worker("w1", extra_env=FAST)
    with httpx.Client(base_url=base, timeout=10) as c:
        job_id = c.post("/v1/jobs", json=job_body(LONG)).json()["id"]
        wait_for(c, job_id, lambda r: r["status"] == "running", 60, procs, "the job to start")
        r = c.delete(f"/v1/jobs/{job_id}")
        assert r.status_code in (200, 202) and r.json()["cancel_requested"] in (True, False)
        rec = wait_for(c, job_id, finished, 30, procs, "the cancel to land")
        assert rec["status"] == "canceled", rec
        assert c.get(f"/v1/jobs/{job_id}/clip").status_code == 409
        assert stored_files(job_id) == []


def test_cancel_queued_job_and_idempotent_submit(procs, sim):
    base = procs.serve()
    with httpx.Client(base_url=base, timeout=10) as c:
        # No worker yet: the job waits in the queue and cancel is immediate.
        queued = c.post("/v1/jobs", json=job_body(SHORT)).json()["id"]
        r = c.delete(f"/v1/jobs/{queued}")
        assert r.status_code == 200 and r.json()["status"] == "canceled"
        h = {"Idempotency-Key": "lifecycle-1"}
        first = c.post("/v1/jobs", json=job_body(SHORT), headers=h).json()["id"]
        second = c.post("/v1/jobs", json=job_body(SHORT), headers=h).json()["id"]
        assert first == second
        procs.worker("w1", extra_env=FAST)
        rec = wait_for(c, first, finished, 120, procs, "the job to finish")
        assert rec["status"] == expected_end(sim) and rec["attempts"] == 1
        assert c.post("/v1/jobs", json=job_body(SHORT), headers=h).json()["id"] == first
        assert c.get(f"/v1/jobs/{queued}").json()["status"] == "canceled"
        listed = [j["id"] for j in c.get("/v1/jobs").json()["jobs"]]
        assert listed == [first, queued]


def test_retries_exhausted_then_failed(procs, sim, tmp_path):
    """Every attempt fails after the pipeline ran (the worker's result storage is
    broken): the job is retried up to the limit, then failed with the reason."""
    base = procs.serve()
    broken = tmp_path / "storage-is-a-file"
    broken.write_text("not a directory")
    procs.worker("w1", extra_env={**FAST, "INTERSCENE_MAX_ATTEMPTS": "2",
                                  "INTERSCENE_STORAGE_DIR": str(broken)})
    with httpx.Client(base_url=base, timeout=10) as c:
        job_id = c.post("/v1/jobs", json=job_body(SHORT)).json()["id"]
        rec = wait_for(c, job_id, finished, 240, procs, "the job to fail")
        assert rec["status"] == "failed" and rec["attempts"] == 2, rec
        assert "failed after 2 attempt(s)" in rec["error"] and "Error" in rec["error"]
        assert c.get(f"/v1/jobs/{job_id}/clip").status_code == 409


def test_sigterm_requeues_the_running_job(procs, sim):
    needs_a_job_that_keeps_running(sim)
    base = procs.serve()
    a = procs.worker("leaving", extra_env=FAST)
    with httpx.Client(base_url=base, timeout=10) as c:
        job_id = c.post("/v1/jobs", json=job_body(LONG)).json()["id"]
        wait_for(c, job_id, lambda r: r["status"] == "running", 60, procs, "the job to start")
        a.send_signal(signal.SIGTERM)
        assert a.wait(30) == 0
        rec = c.get(f"/v1/jobs/{job_id}").json()
        assert rec["status"] == "queued" and rec["attempts"] == 0, rec
        procs.worker("staying", extra_env=FAST)
        wait_for(c, job_id, lambda r: r["status"] == "running", 30, procs, "the job to restart")
        c.delete(f"/v1/jobs/{job_id}")  # no need to simulate the whole clip
        assert wait_for(c, job_id, finished, 30, procs, "the cancel")["status"] == "canceled"
