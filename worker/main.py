"""The simulation worker: reads jobs from the Redis queue and runs the pipeline.

    run_worker(name=None, max_jobs=None)

For each delivered job the worker marks it running, calls

    worker.pipeline.run_job(scene, instruction, options, progress, should_cancel) -> JobResult

(or whatever `settings.pipeline` names, "module:function"), stores the result files
and completes the job in one Lua script. While the pipeline runs, a heartbeat
thread renews the worker's claim on the stream entry (so a live long job is not
taken over), writes progress, and picks up cancel requests; `should_cancel()` only
reads a flag, so the pipeline may call it every control step.

Outcomes:
- JobResult with error None      -> succeeded (files stored)
- JobResult with error set       -> failed with that reason, partial files stored
- services.errors.InputError     -> failed, not retried
- services.errors.JobCanceled    -> canceled (user), failed (wall-clock limit),
                                    requeued (worker shutting down) or dropped
                                    (another worker finished or took over the job)
- any other exception            -> retried up to settings.max_attempts, then failed

SIGTERM/SIGINT: stop taking jobs, ask the running pipeline to stop and put its job
back in the queue (not counted as an attempt); a second signal exits at once (the
job is then taken over by another worker once its entry goes idle).

Batch jobs store a reference to their batch's scene (services.batches); the worker
keeps the parsed scene per batch, so a batch's scene is parsed once per worker and
its MuJoCo model built once (simulation.scene_model's cache by content hash). The
mesh hull cache directory (INTERSCENE_CACHE_DIR) is made absolute at start-up so
every worker of a host started with the same setting shares it.

Unless INTERSCENE_WEBHOOKS_IN_WORKER=0, each worker also runs a webhook sender
thread (services.webhooks); it only does network I/O, never the simulation's work.
"""
from __future__ import annotations

import importlib
import logging
import os
import re
import secrets
import signal
import socket
import threading
import time
import traceback
from typing import Any, Callable

import redis

from services.config import Settings, get_settings
from services.errors import InputError, JobCanceled, JobTimeout
from services.queue import Delivery, JobQueue
from services.batches import load_job_request
from services.schemas import JobResult, field_errors_from_pydantic
from services.storage import Storage, get_storage, result_name, scene_name

log = logging.getLogger("interscene.worker")

_FORMAT = re.compile(r"^[a-z0-9]{1,16}$")
TICK_S = 0.5  # progress/cancel poll period of the heartbeat thread
DEFER_WAIT_S = 0.25  # pause after a job was deferred (its caller is at its running-jobs limit)
WEBHOOK_DRAIN_S = 3.0  # on exit, time to deliver webhooks that are due
SWEEP_EVERY_S = 3600.0  # housekeeping of expired results, when idle
FINISH_RETRY_S = 30.0  # how long a finished attempt keeps offering its result while Redis is away


def load_pipeline(spec: str) -> Callable[..., Any]:
    module, _, func = spec.partition(":")
    if not module or not func:
        raise ValueError(f"pipeline must be 'module:function', got {spec!r}")
    return getattr(importlib.import_module(module), func)


class JobControl:
    """Progress, cancel and lease handling for the one job a worker runs."""

    def __init__(self, queue: JobQueue, d: Delivery, consumer: str, settings: Settings,
                 wall_clock_s: float, shutting_down: bool = False):
        self.queue, self.d, self.consumer, self.settings = queue, d, consumer, settings
        # A little after the limit itself: the pipeline enforces the same limit and
        # ends with a partial clip; this is the backstop when it does not. At least
        # 1 s after it: writing the partial clip and its motion figures takes a few
        # tenths of a second on a busy core, and a short limit left only 0.1 s.
        self.deadline = time.monotonic() + wall_clock_s + max(1.0, min(5.0, 0.05 * wall_clock_s))
        self.wall_clock_s = wall_clock_s
        self.flags: set[str] = {"shutdown"} if shutting_down else set()
        self._progress: float | None = None
        self._written: float | None = None
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._loop, name=f"heartbeat-{d.job_id}", daemon=True)
        self._last_renew = time.monotonic()

    # Callables handed to the pipeline ------------------------------------------
    def progress(self, value: float) -> None:
        try:
            v = float(value)
        except (TypeError, ValueError):
            return
        if v == v:  # not NaN
            self._progress = min(max(v, 0.0), 1.0)

    def should_cancel(self) -> bool:
        if time.monotonic() > self.deadline:
            self.flags.add("timeout")
        return bool(self.flags)

    # -----------------------------------------------------------------------------
    def shutdown(self) -> None:
        self.flags.add("shutdown")

    @property
    def reason(self) -> str | None:
        for r in ("finished", "lost", "cancel", "timeout", "shutdown"):
            if r in self.flags:
                return r
        return None

    def __enter__(self) -> "JobControl":
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self._stop.set()
        self._thread.join(timeout=5)

    def _loop(self) -> None:
        hb = max(0.2, float(self.settings.heartbeat_s))
        period = min(TICK_S, hb)
        while not self._stop.wait(period):
            now = time.monotonic()
            renew = now - self._last_renew >= hb
            p = self._progress
            try:
                st = self.queue.tick(self.d, self.consumer, p if p != self._written else None, renew)
            except redis.RedisError as exc:
                log.warning("heartbeat for job %s failed: %s", self.d.job_id, exc)
                continue
            if renew:
                self._last_renew = now
            self._written = p
            if st.status in ("succeeded", "failed", "canceled") or st.status is None:
                self.flags.add("finished")
            elif not st.owned:
                self.flags.add("lost")
            if st.cancel:
                self.flags.add("cancel")
            if now > self.deadline:
                self.flags.add("timeout")


class _HardTimeout:
    """SIGALRM-based backstop for a pipeline that ignores should_cancel()."""

    def __init__(self, seconds: float):
        self.seconds = seconds
        self.active = threading.current_thread() is threading.main_thread() and hasattr(signal, "setitimer")

    def _fire(self, signum, frame):
        raise JobTimeout(f"exceeded the hard wall-clock limit of {self.seconds:.0f} s")

    def __enter__(self):
        if self.active:
            self._old = signal.signal(signal.SIGALRM, self._fire)
            signal.setitimer(signal.ITIMER_REAL, max(self.seconds, 0.01))
        return self

    def __exit__(self, *exc):
        if self.active:
            signal.setitimer(signal.ITIMER_REAL, 0)
            signal.signal(signal.SIGALRM, self._old)


class Worker:
    def __init__(self, queue: JobQueue | None = None, storage: Storage | None = None,
                 run_job: Callable[..., JobResult] | None = None, name: str | None = None,
                 settings: Settings | None = None):
        self.settings = settings or get_settings()
        self.queue = queue or JobQueue(settings=self.settings)
        self.storage = storage or get_storage(self.settings)
        # Mesh hulls decomposed by any worker are kept in the result store's shared
        # area, so a mesh is decomposed once for all workers, not once per host.
        from simulation.meshes import use_shared_hull_store

        use_shared_hull_store(self.storage)
        self.run_job = run_job or load_pipeline(self.settings.pipeline)
        self.name = name or f"{socket.gethostname()}-{os.getpid()}"
        self._stopping = threading.Event()
        self._current: JobControl | None = None
        self._next_sweep = time.monotonic() + 60.0  # first sweep a minute after start

    # --- control -------------------------------------------------------------------
    def stop(self) -> None:
        """Graceful stop: no new jobs; the running one is asked to stop and requeued."""
        self._stopping.set()
        cur = self._current
        if cur is not None:
            cur.shutdown()

    @property
    def stopping(self) -> bool:
        return self._stopping.is_set()

    def run(self, max_jobs: int | None = None) -> int:
        """Process jobs until stopped or `max_jobs` jobs were run. Returns the count."""
        log.info("worker %s started (queue %s)", self.name, self.queue.stream)
        sender = self._start_webhooks()
        try:
            return self._loop(max_jobs)
        finally:
            if sender is not None:  # deliver what is due already (bounded), then go
                sender.stop(drain_s=WEBHOOK_DRAIN_S)
                sender.thread.join(WEBHOOK_DRAIN_S + self.settings.webhook_timeout_s)

    def _start_webhooks(self):
        if not self.settings.webhooks_in_worker:
            return None
        try:
            from services.webhooks import start_sender_thread

            return start_sender_thread(self.settings, name=self.name)
        except Exception as exc:  # webhooks must never keep the worker from working
            log.warning("webhook sender not started: %s", exc)
            return None

    def _loop(self, max_jobs: int | None) -> int:
        done = 0
        backoff = 0.5
        while not self.stopping and (max_jobs is None or done < max_jobs):
            try:
                d = self.queue.fetch(self.name)
                backoff = 0.5
            except redis.RedisError as exc:
                log.warning("redis unavailable (%s); retrying in %.1f s", exc, backoff)
                self.queue._group_ready = False  # Redis may have restarted empty
                self._stopping.wait(backoff)
                backoff = min(backoff * 2, 10.0)
                continue
            if d is None:
                self._maybe_sweep()
                continue
            try:
                if self.process(d) is not None:
                    done += 1
            except redis.RedisError as exc:
                # The entry stays pending; it is reclaimed once idle.
                log.warning("redis error while handling job %s: %s", d.job_id, exc)
        log.info("worker %s stopping after %d job(s)", self.name, done)
        return done

    def _maybe_sweep(self) -> None:
        now = time.monotonic()
        if now < self._next_sweep:
            return
        self._next_sweep = now + SWEEP_EVERY_S
        try:
            n = sweep_results(self.queue, self.storage, self.settings.finished_ttl_s)
            if n:
                log.info("deleted the results of %d expired job(s)", n)
        except Exception as exc:  # housekeeping must never stop the worker
            log.warning("result sweep failed: %s", exc)

    # --- one job ----------------------------------------------------------------------
    def process(self, d: Delivery) -> str | None:
        """Handle one delivery. Returns the outcome when the job was run, else None."""
        action, attempt = self.queue.start(d, self.name)
        if action == "deferred":
            log.debug("job %s: deferred (its caller is at its running-jobs limit)", d.job_id)
            self._stopping.wait(DEFER_WAIT_S)
            return None
        if action != "run":
            log.info("job %s: %s (entry %s), skipped", d.job_id, action, d.entry_id)
            return None
        log.info("job %s: attempt %d%s", d.job_id, attempt, " (reclaimed)" if d.reclaimed else "")
        t0 = time.monotonic()
        outcome = self._run(d, attempt)
        log.info("job %s: %s in %.2f s", d.job_id, outcome, time.monotonic() - t0)
        return outcome

    def _fail(self, d: Delivery, msg: str) -> str:
        _, final = self.queue.finish(d, "failed", error=msg)
        return final

    def _run(self, d: Delivery, attempt: int) -> str:
        try:
            req = load_job_request(self.queue, d.job_id)
        except redis.RedisError:
            raise
        except Exception as exc:  # pydantic.ValidationError mostly
            errors = getattr(exc, "errors", None)
            if callable(errors):
                msg = "; ".join(f"{'.'.join(map(str, e.loc))}: {e.msg}" for e in field_errors_from_pydantic(exc))
            else:
                msg = str(exc)
            return self._fail(d, f"invalid request: {msg}")
        if req is None:
            return self._fail(d, "the job's request data is missing (expired or deleted)")

        limit = float(self.settings.job_wall_clock_s)
        ctl = JobControl(self.queue, d, self.name, self.settings, limit, shutting_down=self.stopping)
        token = f"{attempt}-{secrets.token_hex(4)}"
        self._current = ctl
        try:
            with ctl:
                try:
                    with _HardTimeout(limit + max(0.0, float(self.settings.job_kill_grace_s))):
                        result = self.run_job(req.scene, req.instruction, req.options,
                                              ctl.progress, ctl.should_cancel)
                except JobCanceled:
                    return self._after_cancel(d, ctl, attempt)
                except JobTimeout as exc:
                    return self._fail(d, str(exc))
                except InputError as exc:
                    return self._fail(d, f"invalid input: {exc}")
                except Exception as exc:
                    return self._retry_or_fail(d, ctl, attempt, exc)
                if ctl.reason == "finished":
                    log.info("job %s: finished elsewhere meanwhile; result dropped", d.job_id)
                    return "dropped"
                # Even if another worker took the entry over ("lost"), a finished
                # result is offered: the first completion wins, the other is dropped.
                try:
                    return self._complete(d, token, result, scene=req.scene)
                except redis.RedisError:
                    # Whether the finish landed is unknown: keep the files. If it did
                    # not, the entry is reclaimed and the next winner deletes them.
                    raise
                except Exception as exc:
                    self._delete_attempt(d.job_id, token)
                    return self._retry_or_fail(d, ctl, attempt, exc)
        finally:
            self._current = None

    def _after_cancel(self, d: Delivery, ctl: JobControl, attempt: int) -> str:
        reason = ctl.reason
        if reason in ("finished", "lost"):
            return "dropped"
        if reason == "timeout":
            return self._fail(d, f"exceeded the wall-clock limit of {ctl.wall_clock_s:g} s")
        if reason == "shutdown":
            st = self.queue.requeue(d, self.name, "", count_attempt=False)
            log.info("job %s: requeued for shutdown (%s)", d.job_id, st)
            return "requeued"
        _, final = self.queue.finish(d, "canceled")
        return final

    def _retry_or_fail(self, d: Delivery, ctl: JobControl, attempt: int, exc: BaseException) -> str:
        msg = f"{type(exc).__name__}: {exc}"
        log.warning("job %s attempt %d raised %s\n%s", d.job_id, attempt, msg,
                    "".join(traceback.format_exception(exc)[-6:]))
        if ctl.reason in ("finished", "lost"):
            return "dropped"
        if ctl.reason == "cancel":
            _, final = self.queue.finish(d, "canceled")
            return final
        if attempt < self.settings.max_attempts:
            st = self.queue.requeue(d, self.name, f"attempt {attempt}: {msg}", count_attempt=True)
            return "retrying" if st == "queued" else st
        return self._fail(d, f"failed after {attempt} attempt(s): {msg}")

    def _complete(self, d: Delivery, token: str, result: Any, scene: Any = None) -> str:
        """Store the attempt's files under `token`, with the job's scene beside them
        (`<token>/scene.json`: GLB and MP4 made later from the clip draw its furniture),
        then finish the job; the first completion wins."""
        files = getattr(result, "files", None)
        metrics = getattr(result, "metrics", None)
        error = getattr(result, "error", None)
        if not isinstance(files, dict):
            raise TypeError(f"run_job returned {type(result).__name__}, expected JobResult")
        stored: list[str] = []
        for fmt, data in files.items():
            if not isinstance(fmt, str) or not _FORMAT.match(fmt):
                raise ValueError(f"bad result format name {fmt!r}")
            self.storage.put(d.job_id, result_name(token, fmt), bytes(data))
            stored.append(fmt)
        if scene is not None and stored:
            self.storage.put(d.job_id, scene_name(token), scene.model_dump_json(exclude_none=True).encode())
        outcome = "failed" if error else "succeeded"
        if outcome == "succeeded" and not stored:
            outcome, error = "failed", "the pipeline produced no result files"
        won, final = self._finish_with_retry(d, outcome, error=str(error) if error else None,
                                             metrics=dict(metrics) if metrics else {},
                                             formats=stored, result_prefix=token)
        if not won or final == "canceled":
            self._delete_attempt(d.job_id, token)
        else:
            self._delete_others(d.job_id, token)  # leftovers of attempts that died
        return final if won else "dropped"

    def _finish_with_retry(self, d: Delivery, outcome: str, **kw) -> tuple[bool, str]:
        """queue.finish, repeated while Redis is unreachable (a restart, a failover).
        Safe to repeat: a finish that landed but whose reply was lost answers the
        same on the next try (same result_prefix)."""
        deadline = time.monotonic() + FINISH_RETRY_S
        backoff = 0.25
        while True:
            try:
                return self.queue.finish(d, outcome, **kw)
            except redis.RedisError as exc:
                if time.monotonic() + backoff > deadline:
                    raise
                log.warning("job %s: could not store the outcome (%s); retrying in %.2f s", d.job_id, exc, backoff)
                time.sleep(backoff)
                backoff = min(backoff * 2, 4.0)

    def _delete_attempt(self, job_id: str, token: str) -> None:
        for name in self.storage.list(job_id):
            if name.startswith(token + "/"):
                self.storage.delete(job_id, name)

    def _delete_others(self, job_id: str, token: str) -> None:
        try:
            for name in self.storage.list(job_id):
                if not name.startswith(token + "/"):
                    self.storage.delete(job_id, name)
        except Exception as exc:  # cosmetic; never fail a finished job over it
            log.warning("job %s: could not clean old attempts: %s", job_id, exc)


def sweep_results(queue: JobQueue, storage: Storage, older_than_s: float) -> int:
    """Delete stored results whose job record is gone (expired after finishing)
    and that nothing touched for `older_than_s`. Returns the number of jobs."""
    cutoff = time.time() - older_than_s
    n = 0
    for job_id, mtime in list(storage.iter_jobs()):
        if mtime < cutoff and not queue.r.exists(queue.job_key(job_id)):
            storage.delete(job_id)
            n += 1
    return n


def warm_up() -> None:
    """Import what a first job would (MuJoCo, the mesh tools) at start-up, so that
    cost is not in the first job's latency and scene timings."""
    try:
        import mujoco  # noqa: F401

        import simulation.meshes  # noqa: F401
    except Exception as exc:  # the job reports a real problem with its own error
        log.warning("warm-up import failed: %s", exc)


def run_worker(name: str | None = None, max_jobs: int | None = None,
               settings: Settings | None = None) -> int:
    """Entry point of `interscene worker`."""
    logging.basicConfig(level=os.environ.get("INTERSCENE_LOG_LEVEL", "INFO"),
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    settings = settings or get_settings()
    cache = os.path.abspath(os.path.expanduser(settings.cache_dir))
    os.environ["INTERSCENE_CACHE_DIR"] = cache  # simulation.meshes reads it; shared by this host's workers
    log.info("mesh hull cache: %s", cache)
    worker = Worker(name=name, settings=settings)
    warm_up()

    def on_signal(signum, frame):
        if worker.stopping:
            log.warning("second signal: exiting now")
            raise SystemExit(128 + signum)
        log.info("signal %d: finishing up", signum)
        worker.stop()

    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, on_signal)
        signal.signal(signal.SIGINT, on_signal)
    try:
        return worker.run(max_jobs=max_jobs)
    finally:
        worker.queue.close()
