"""Queue, storage and worker logic on a real Redis, in-process.

The pipeline here is a small test double (a function in this file) so every
branch of the worker can be driven quickly and deterministically; the same paths
against the real `worker.pipeline.run_job` and real worker processes are in
test_worker_lifecycle.py.
"""
from __future__ import annotations

import threading
import time

import pytest
import redis

from services.config import get_settings
from services.errors import InputError, JobCanceled
from services.queue import GROUP, IdempotencyConflict, JobQueue
from services.schemas import JobResult, JobStatus, parse_job_request
from services.storage import LocalStorage, ObjectNotFound, StorageError, result_name, scene_name
from worker.main import Worker


def attempt_files(prefix: str) -> list[str]:
    """What a worker stores for one attempt of a job with the FakePipeline's files:
    the clip in both formats and the job's scene beside it."""
    return sorted([result_name(prefix, "json"), result_name(prefix, "npz"), scene_name(prefix)])


def request(seconds: float = 1.0, seed: int = 0, **over):
    body = {
        "scene": {"objects": [{"id": "chair1", "kind": "chair", "pose": {"position": [2, 0, 0], "yaw_deg": 180}}],
                  "character": {"position": [0, 0]}},
        "instruction": {"actions": [{"do": "idle", "seconds": seconds}]},
        "options": {"seed": seed},
    }
    body.update(over)
    return parse_job_request(body)


class FakePipeline:
    """Test double for worker.pipeline.run_job with scripted behaviour."""

    def __init__(self, steps: int = 3, step_s: float = 0.01, fail_times: int = 0, mode: str = "ok"):
        self.steps, self.step_s, self.fail_times, self.mode = steps, step_s, fail_times, mode
        self.calls = 0
        self.started = threading.Event()

    def __call__(self, scene, instruction, options, progress, should_cancel):
        self.calls += 1
        self.started.set()
        if self.mode == "input":
            raise InputError(["scene", "objects", 0], "no seat found on this mesh")
        if self.calls <= self.fail_times:
            raise RuntimeError(f"boom {self.calls}")
        for i in range(self.steps):
            if self.mode != "ignore_cancel" and should_cancel():
                raise JobCanceled()
            progress((i + 1) / self.steps)
            time.sleep(self.step_s)
        files = {"npz": b"NPZ" + bytes([options.seed % 256]), "json": b'{"frames": []}'}
        if self.mode == "sim_error":
            return JobResult(files={"npz": b"partial"}, metrics={"frames": 10}, error="the character fell")
        return JobResult(files=files, metrics={"frames": self.steps, "seed": options.seed})


def make(service_env, tmp_path, **overrides):
    settings = get_settings().with_overrides(**overrides)
    q = JobQueue(settings=settings)
    q.ensure_group()
    storage = LocalStorage(tmp_path / "results")
    return settings, q, storage


def drain(w: Worker, q: JobQueue, n: int = 10, block_ms: int = 50) -> list:
    out = []
    for _ in range(n):
        d = q.fetch(w.name, block_ms)
        if d is None:
            break
        out.append(w.process(d))
    return out


# --- storage ------------------------------------------------------------------------


def test_local_storage_roundtrip_and_confinement(tmp_path):
    s = LocalStorage(tmp_path / "root")
    s.put("job1", "1-ab/clip.npz", b"abc")
    assert s.get("job1", "1-ab/clip.npz") == b"abc" and s.exists("job1", "1-ab/clip.npz")
    assert s.path("job1", "1-ab/clip.npz").read_bytes() == b"abc"
    assert s.list("job1") == ["1-ab/clip.npz"] and s.url("job1", "1-ab/clip.npz") is None
    for job_id, name in [("job1", "../x"), ("job1", "/etc/passwd"), ("../job", "a"), ("job1", "a/../../b"),
                         ("job1", ""), ("job1", "a//b"), ("", "a")]:
        with pytest.raises(StorageError):
            s.put(job_id, name, b"x")
    # a symlink planted inside the root must not lead out of it
    (tmp_path / "outside").mkdir()
    (tmp_path / "root" / "job1" / "link").symlink_to(tmp_path / "outside")
    with pytest.raises(StorageError):
        s.put("job1", "link/evil", b"x")
    with pytest.raises(ObjectNotFound):
        s.get("job1", "missing.npz")
    s.delete("job1", "1-ab/clip.npz")
    assert not s.exists("job1", "1-ab/clip.npz") and not (tmp_path / "root" / "job1" / "1-ab").exists()
    s.put("job1", "x", b"1")
    s.delete("job1")
    assert s.list("job1") == []


# --- submit / get / list / idempotency ------------------------------------------------


def test_submit_get_and_list_pages(queue):
    ids = [queue.submit(request(seed=i), None)[0] for i in range(5)]
    assert len(set(ids)) == 5 and ids == sorted(ids)  # time-ordered ids
    rec = queue.get(ids[0])
    assert rec.status == JobStatus.queued and rec.attempts == 0 and rec.progress == 0
    page1, cur = queue.list(limit=2)
    page2, cur2 = queue.list(limit=2, cursor=cur)
    page3, cur3 = queue.list(limit=2, cursor=cur2)
    assert [r.id for r in page1 + page2 + page3] == ids[::-1] and cur3 is None
    assert queue.get("0" * 24) is None
    assert queue.stats()["counters"]["submitted"] == 5


def test_idempotency_key(queue):
    a, created = queue.submit(request(), "key-1")
    b, again = queue.submit(request(), "key-1")
    assert created and not again and a == b
    with pytest.raises(IdempotencyConflict):
        queue.submit(request(seed=1), "key-1")
    c, created = queue.submit(request(), "key-1", client="other-client")
    assert created and c != a
    assert queue.r.xlen(queue.stream) == 2


def test_metadata_is_returned_untouched(queue):
    meta = {"user": "ana", "nested": {"a": [1, 2.5, None, True]}}
    job_id, _ = queue.submit(request(metadata=meta))
    assert queue.get(job_id).metadata == meta


# --- worker outcomes ----------------------------------------------------------------


def test_success_stores_one_result(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path)
    fake = FakePipeline()
    w = Worker(queue=q, storage=storage, run_job=fake, name="w1", settings=settings)
    job_id, _ = q.submit(request(seed=5))
    assert drain(w, q) == ["succeeded"]
    rec = q.get(job_id)
    assert rec.status == JobStatus.succeeded and rec.progress == 1.0 and rec.attempts == 1
    assert rec.formats == ["json", "npz"] and rec.metrics == {"frames": 3, "seed": 5}
    assert rec.started_at and rec.finished_at and rec.error is None
    prefix = q.get_raw(job_id)["result_prefix"]
    assert storage.get(job_id, result_name(prefix, "npz")) == b"NPZ\x05"
    assert storage.list(job_id) == attempt_files(prefix)  # the clip files and the scene
    assert q.load_request(job_id) is None  # request payload freed when finished
    assert q.r.ttl(q.job_key(job_id)) > 0  # finished records expire
    assert q.stats() == {"counters": {"submitted": 1, "finished:succeeded": 1}, "stream_length": 0, "pending": 0}


def test_simulation_error_fails_but_keeps_partial_clip(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path)
    w = Worker(queue=q, storage=storage, run_job=FakePipeline(mode="sim_error"), name="w1", settings=settings)
    job_id, _ = q.submit(request())
    assert drain(w, q) == ["failed"]
    rec = q.get(job_id)
    assert rec.status == JobStatus.failed and rec.error == "the character fell" and rec.formats == ["npz"]
    assert rec.attempts == 1 and rec.metrics == {"frames": 10}
    assert storage.get(job_id, result_name(q.get_raw(job_id)["result_prefix"], "npz")) == b"partial"


def test_input_error_fails_without_retry(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path, max_attempts=3)
    fake = FakePipeline(mode="input")
    w = Worker(queue=q, storage=storage, run_job=fake, name="w1", settings=settings)
    job_id, _ = q.submit(request())
    assert drain(w, q) == ["failed"]
    rec = q.get(job_id)
    assert fake.calls == 1 and rec.attempts == 1
    assert rec.error == "invalid input: scene.objects.0: no seat found on this mesh"


def test_exceptions_are_retried_then_succeed(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path, max_attempts=3)
    fake = FakePipeline(fail_times=2)
    w = Worker(queue=q, storage=storage, run_job=fake, name="w1", settings=settings)
    job_id, _ = q.submit(request())
    assert drain(w, q) == ["retrying", "retrying", "succeeded"]
    rec = q.get(job_id)
    assert rec.status == JobStatus.succeeded and rec.attempts == 3 and fake.calls == 3


def test_retries_exhausted_fail_with_the_reason(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path, max_attempts=2)
    fake = FakePipeline(fail_times=99)
    w = Worker(queue=q, storage=storage, run_job=fake, name="w1", settings=settings)
    job_id, _ = q.submit(request())
    assert drain(w, q) == ["retrying", "failed"]
    rec = q.get(job_id)
    assert rec.status == JobStatus.failed and rec.attempts == 2 and fake.calls == 2
    assert rec.error == "failed after 2 attempt(s): RuntimeError: boom 2"
    assert q.stats()["pending"] == 0 and q.r.xlen(q.stream) == 0


def test_storage_failure_is_retried(service_env, tmp_path):
    settings, q, _ = make(service_env, tmp_path, max_attempts=2)
    blocker = tmp_path / "not-a-dir"
    blocker.write_text("x")
    w = Worker(queue=q, storage=LocalStorage(blocker), run_job=FakePipeline(), name="w1", settings=settings)
    job_id, _ = q.submit(request())
    assert drain(w, q) == ["retrying", "failed"]
    rec = q.get(job_id)
    assert rec.status == JobStatus.failed and "failed after 2 attempt(s)" in rec.error


# --- cancel -------------------------------------------------------------------------


def test_cancel_queued_is_immediate(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path)
    fake = FakePipeline()
    w = Worker(queue=q, storage=storage, run_job=fake, name="w1", settings=settings)
    job_id, _ = q.submit(request())
    assert q.cancel(job_id) == "canceled"
    assert q.get(job_id).status == JobStatus.canceled
    assert drain(w, q) == [] and fake.calls == 0
    assert q.cancel(job_id) == "canceled"  # idempotent
    assert q.cancel("f" * 24) == "missing"


def test_cancel_delivered_but_not_started(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path)
    fake = FakePipeline()
    w = Worker(queue=q, storage=storage, run_job=fake, name="w1", settings=settings)
    job_id, _ = q.submit(request())
    d = q.fetch("w1", 50)
    assert q.cancel(job_id) == "canceled"
    assert w.process(d) is None and fake.calls == 0
    assert q.stats()["pending"] == 0


def test_cancel_running_job(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path, heartbeat_s=0.2)
    fake = FakePipeline(steps=1000, step_s=0.01)
    w = Worker(queue=q, storage=storage, run_job=fake, name="w1", settings=settings)
    job_id, _ = q.submit(request())
    d = q.fetch("w1", 50)
    t = threading.Thread(target=lambda: w.process(d))
    t.start()
    assert fake.started.wait(5)
    time.sleep(0.7)
    assert q.get(job_id).progress > 0  # progress flows back while running
    assert q.cancel(job_id) == "canceling"
    assert q.get(job_id).cancel_requested
    t.join(10)
    assert not t.is_alive()
    rec = q.get(job_id)
    assert rec.status == JobStatus.canceled and rec.formats == [] and storage.list(job_id) == []


# --- takeover, heartbeat, duplicate completions -------------------------------------------


def test_dead_consumer_entry_is_reclaimed(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path, claim_min_idle_ms=300)
    job_id, _ = q.submit(request())
    d = q.fetch("dead", 50)
    assert q.start(d, "dead") == ("run", 1)  # ...and then the consumer dies
    w = Worker(queue=q, storage=storage, run_job=FakePipeline(), name="alive", settings=settings)
    assert q.fetch("alive", 50) is None  # not idle long enough yet
    time.sleep(0.4)
    d2 = q.fetch("alive", 50)
    assert d2 is not None and d2.reclaimed and d2.job_id == job_id
    assert w.process(d2) == "succeeded"
    rec = q.get(job_id)
    assert rec.status == JobStatus.succeeded and rec.attempts == 2
    assert q.stats()["pending"] == 0


def test_deaths_count_as_attempts(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path, claim_min_idle_ms=100, max_attempts=2)
    job_id, _ = q.submit(request())
    for i in range(2):
        time.sleep(0.15)
        d = q.fetch(f"dies-{i}", 50)
        assert q.start(d, f"dies-{i}")[0] == "run"
    time.sleep(0.15)
    d = q.fetch("last", 50)
    assert q.start(d, "last") == ("exhausted", 2)
    rec = q.get(job_id)
    assert rec.status == JobStatus.failed and "gave up after 2 attempts" in rec.error
    assert "dies-1 stopped responding" in rec.error
    assert q.stats()["pending"] == 0


def test_heartbeat_keeps_a_live_job(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path, claim_min_idle_ms=400, heartbeat_s=0.1)
    fake = FakePipeline(steps=60, step_s=0.02)  # 1.2 s, three times the idle limit
    w = Worker(queue=q, storage=storage, run_job=fake, name="busy", settings=settings)
    job_id, _ = q.submit(request())
    d = q.fetch("busy", 50)
    t = threading.Thread(target=lambda: w.process(d))
    t.start()
    stolen = []
    while t.is_alive():
        got = q.fetch("thief", 50)
        if got is not None:
            stolen.append(got)
    t.join()
    assert stolen == [] and q.get(job_id).status == JobStatus.succeeded and fake.calls == 1


def test_first_completion_wins(service_env, tmp_path):
    """A worker presumed dead finishes after another one already did: its result
    is dropped and exactly one result is stored."""
    settings, q, storage = make(service_env, tmp_path, claim_min_idle_ms=100)
    job_id, _ = q.submit(request(seed=1))
    slow = q.fetch("slow", 50)
    assert q.start(slow, "slow")[0] == "run"
    time.sleep(0.15)
    fast = Worker(queue=q, storage=storage, run_job=FakePipeline(), name="fast", settings=settings)
    d = q.fetch("fast", 50)
    assert d.reclaimed and fast.process(d) == "succeeded"
    first = q.get_raw(job_id)
    # The slow one comes back and completes too.
    late = Worker(queue=q, storage=storage, run_job=FakePipeline(), name="slow", settings=settings)
    assert late._complete(slow, "1-late", JobResult(files={"npz": b"late", "json": b"{}"})) == "dropped"
    assert q.get_raw(job_id)["result_prefix"] == first["result_prefix"]
    assert storage.list(job_id) == attempt_files(first["result_prefix"])
    assert q.stats()["counters"]["finished:succeeded"] == 1


def test_a_finish_whose_reply_was_lost_keeps_its_result(service_env, tmp_path):
    """Redis ran the finish but the reply never came back (Redis killed right
    after, the connection cut): the retry must be told it won, not that another
    completion came first, or the worker deletes the only stored result."""
    settings, q, storage = make(service_env, tmp_path)
    job_id, _ = q.submit(request())
    real_finish, answers = q.finish, []

    def reply_lost_once(*args, **kwargs):
        answers.append(real_finish(*args, **kwargs))
        if len(answers) == 1:
            raise redis.ConnectionError("connection reset after the script ran")
        return answers[-1]

    q.finish = reply_lost_once
    w = Worker(queue=q, storage=storage, run_job=FakePipeline(), name="w", settings=settings)
    assert w.process(q.fetch("w", 50)) == "succeeded"
    assert answers == [(True, "succeeded"), (True, "succeeded")]
    raw = q.get_raw(job_id)
    assert raw["status"] == "succeeded"
    assert storage.list(job_id) == attempt_files(raw["result_prefix"])
    assert q.stats()["counters"]["finished:succeeded"] == 1


def test_a_start_sent_twice_is_one_attempt(service_env, tmp_path):
    """redis-py re-sends a command whose reply was lost (a Redis restart): the
    start script then runs twice with the same arguments. That is one attempt,
    not a reclaim that uses up the job's attempts and blames its own worker."""
    settings, q, storage = make(service_env, tmp_path)
    job_id, _ = q.submit(request())
    real_start = q._start

    def sent_twice(*args, **kwargs):
        real_start(*args, **kwargs)
        return real_start(*args, **kwargs)

    q._start = sent_twice
    d = q.fetch("w", 50)
    assert q.start(d, "w") == ("run", 1)
    raw = q.get_raw(job_id)
    assert raw["attempts"] == "1" and "last_error" not in raw
    # A real reclaim (a new call, another worker) still counts.
    q._start = real_start
    assert q.start(d, "other") == ("run", 2)
    assert "stopped responding" in q.get_raw(job_id)["last_error"]


def test_a_submit_sent_twice_is_one_job(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path)
    real_submit = q._submit

    def sent_twice(*args, **kwargs):
        real_submit(*args, **kwargs)
        return real_submit(*args, **kwargs)

    q._submit = sent_twice
    job_id, _ = q.submit(request())
    assert q.stats()["counters"]["submitted"] == 1 and q.stats()["stream_length"] == 1
    d = q.fetch("w", 50)
    assert d.job_id == job_id and q.start(d, "w") == ("run", 1)


def test_repeated_finish_is_answered_by_prefix(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path)
    q.submit(request())
    d = q.fetch("w", 50)
    assert q.start(d, "w")[0] == "run"
    assert q.finish(d, "succeeded", formats=["npz"], result_prefix="1-aaaa") == (True, "succeeded")
    assert q.finish(d, "succeeded", formats=["npz"], result_prefix="1-aaaa") == (True, "succeeded")
    assert q.finish(d, "succeeded", formats=["npz"], result_prefix="2-bbbb") == (False, "succeeded")
    assert q.finish(d, "failed", error="x") == (False, "succeeded")


def test_finish_with_redis_away_keeps_files_for_the_next_attempt(service_env, tmp_path, monkeypatch):
    """The outcome could not be stored at all: the files stay (the finish may have
    landed), the entry is reclaimed, and the attempt that wins deletes them."""
    import worker.main as worker_main

    monkeypatch.setattr(worker_main, "FINISH_RETRY_S", 0.3)
    settings, q, storage = make(service_env, tmp_path, claim_min_idle_ms=100)
    job_id, _ = q.submit(request())
    cut_off = JobQueue(settings=settings)

    def unreachable(*args, **kwargs):
        raise redis.ConnectionError("Error 111 connecting: Connection refused")

    cut_off.finish = unreachable
    first = Worker(queue=cut_off, storage=storage, run_job=FakePipeline(), name="first", settings=settings)
    with pytest.raises(redis.ConnectionError):
        first.process(cut_off.fetch("first", 50))
    left = storage.list(job_id)
    assert len(left) == 3 and q.get_raw(job_id)["status"] == "running"
    time.sleep(0.15)
    second = Worker(queue=q, storage=storage, run_job=FakePipeline(), name="second", settings=settings)
    d = q.fetch("second", 50)
    assert d is not None and d.reclaimed and second.process(d) == "succeeded"
    raw = q.get_raw(job_id)
    assert raw["result_prefix"].startswith("2-")
    assert storage.list(job_id) == attempt_files(raw["result_prefix"])


def test_lost_lease_stops_the_zombie(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path, claim_min_idle_ms=200, heartbeat_s=0.1)
    job_id, _ = q.submit(request())
    zombie_pipe = FakePipeline(steps=400, step_s=0.01)
    zombie = Worker(queue=q, storage=storage, run_job=zombie_pipe, name="zombie", settings=settings)
    d = q.fetch("zombie", 50)
    out = []
    t = threading.Thread(target=lambda: out.append(zombie.process(d)))
    t.start()
    assert zombie_pipe.started.wait(5)
    # Simulate a network partition: someone else takes the entry over.
    q.r.xclaim(q.stream, GROUP, "other", 0, [d.entry_id], justid=True)
    t.join(10)
    assert out == ["dropped"]
    assert q.get(job_id).status == JobStatus.running  # left for the new owner


# --- limits and shutdown ------------------------------------------------------------------


def test_wall_clock_limit(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path, job_wall_clock_s=0.3)
    w = Worker(queue=q, storage=storage, run_job=FakePipeline(steps=1000, step_s=0.01), name="w", settings=settings)
    job_id, _ = q.submit(request())
    assert drain(w, q) == ["failed"]
    assert "wall-clock limit of 0.3 s" in q.get(job_id).error


def test_hard_timeout_when_pipeline_ignores_cancel(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path, job_wall_clock_s=0.2, job_kill_grace_s=0.2)
    fake = FakePipeline(steps=1000, step_s=0.01, mode="ignore_cancel")
    w = Worker(queue=q, storage=storage, run_job=fake, name="w", settings=settings)
    job_id, _ = q.submit(request())
    t0 = time.monotonic()
    assert drain(w, q) == ["failed"]
    assert time.monotonic() - t0 < 3
    assert "hard wall-clock limit" in q.get(job_id).error


def test_graceful_stop_requeues_without_counting(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path)
    fake = FakePipeline(steps=1000, step_s=0.01)
    w = Worker(queue=q, storage=storage, run_job=fake, name="w", settings=settings)
    job_id, _ = q.submit(request())
    out = []
    t = threading.Thread(target=lambda: out.append(w.run()))
    t.start()
    assert fake.started.wait(5)
    w.stop()
    t.join(10)
    assert not t.is_alive() and out == [1]
    rec = q.get(job_id)
    assert rec.status == JobStatus.queued and rec.attempts == 0
    w2 = Worker(queue=q, storage=storage, run_job=FakePipeline(), name="w2", settings=settings)
    assert drain(w2, q) == ["succeeded"] and q.get(job_id).attempts == 1


def test_max_jobs(service_env, tmp_path):
    settings, q, storage = make(service_env, tmp_path, block_ms=50)
    w = Worker(queue=q, storage=storage, run_job=FakePipeline(), name="w", settings=settings)
    ids = [q.submit(request(seed=i))[0] for i in range(3)]
    assert w.run(max_jobs=2) == 2
    assert [q.get(i).status for i in ids] == [JobStatus.succeeded, JobStatus.succeeded, JobStatus.queued]


def test_sweep_deletes_results_of_expired_jobs_only(service_env, tmp_path):
    import os

    from worker.main import sweep_results

    settings, q, storage = make(service_env, tmp_path)
    live, _ = q.submit(request())
    old = time.time() - 10 * 24 * 3600
    for job_id in (live, "expired0000000000000000", "recent000000000000000000"):
        storage.put(job_id, "1-aa/clip.npz", b"x")
    for job_id in (live, "expired0000000000000000"):
        for p in [tmp_path / "results" / job_id, *(tmp_path / "results" / job_id).rglob("*")]:
            os.utime(p, (old, old))
    assert sweep_results(q, storage, 7 * 24 * 3600) == 1
    assert sorted(j for j, _ in storage.iter_jobs()) == sorted([live, "recent000000000000000000"])
