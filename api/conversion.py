"""Clip conversions for GET /v1/jobs/{id}/clip?format=bvh|glb|mp4: made from the
stored clip on the first request and stored beside it.

MP4 renders run in a child process of the API process, at a lower CPU priority: a
render keeps a core busy for seconds and, run in a thread of the API process, holds
the GIL often enough that every other request waits behind it (bench/bench_api.py,
status reads at 200/s: p99 83-149 ms during a render in a thread, 7.9-9.8 ms with it
in a child, 7.1-8.1 ms with no render). BVH and GLB take milliseconds and stay in the
thread pool."""
from __future__ import annotations

import asyncio
import logging
import multiprocessing
import os
import threading
import time
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool

from starlette.concurrency import run_in_threadpool

from services.config import Settings
from services.storage import Storage, get_storage, result_name

log = logging.getLogger("interscene.api")

RENDER_NICENESS = 10  # below the API's own work: status reads and submits come first
PARENT_POLL_S = 1.0  # how often the render child checks that the API process is still there

_child_storage: Storage | None = None


class ConversionError(Exception):
    """The stored clip could not be converted; `status` is the HTTP status to answer."""

    def __init__(self, status: int, message: str):
        super().__init__(message)
        self.status = status


def convert_stored_clip(storage: Storage, job_id: str, prefix: str, src_fmt: str, fmt: str, name: str,
                        scene_name: str | None) -> tuple[int, str] | None:
    """Convert the stored clip to `fmt` (with the scene stored at `scene_name`, if
    any) and store it as `name`. Returns None, or (HTTP status, message) when it
    cannot: a plain tuple, so the answer crosses a process boundary as it is."""
    from services.exports import ExportError, export_bytes, load_clip, load_scene

    try:
        scene = load_scene(storage.get(job_id, scene_name)) if scene_name else None
        clip = load_clip(storage.get(job_id, result_name(prefix, src_fmt)))
        data = export_bytes(clip, scene, fmt)
    except FileNotFoundError:
        return 404, "the clip file is missing from storage (expired or deleted)"
    except (ExportError, ValueError, KeyError, OSError) as exc:
        return 500, f"could not convert the stored clip to {fmt}: {exc}"
    storage.put(job_id, name, data)
    return None


def _exit_with_parent(parent_pid: int, poll_s: float = PARENT_POLL_S) -> None:
    # A pool worker blocks on its call queue, whose write end it holds itself, so a
    # parent killed outright (SIGKILL, out of memory) never wakes it: it would sit
    # there for good, orphaned, holding its memory.
    while os.getppid() == parent_pid:
        time.sleep(poll_s)
    os._exit(0)


def _start_child(settings: Settings, parent_pid: int) -> None:
    global _child_storage
    threading.Thread(target=_exit_with_parent, args=(parent_pid,), name="exit-with-parent", daemon=True).start()
    os.nice(RENDER_NICENESS)
    _child_storage = get_storage(settings)


def _convert_in_child(*args) -> tuple[int, str] | None:
    return convert_stored_clip(_child_storage, *args)


class ClipConverter:
    """One per API process: MP4s one at a time in a child process (started on the
    first render, kept for the next), the rest in the thread pool."""

    def __init__(self, settings: Settings):
        self.settings = settings
        self._pool: ProcessPoolExecutor | None = None
        self._renders = asyncio.Semaphore(1)

    def _render_pool(self) -> ProcessPoolExecutor:
        if self._pool is None:
            # spawn, not fork: the API process runs threads and an event loop.
            self._pool = ProcessPoolExecutor(max_workers=1, mp_context=multiprocessing.get_context("spawn"),
                                             initializer=_start_child, initargs=(self.settings, os.getpid()))
        return self._pool

    async def convert(self, storage: Storage, job_id: str, prefix: str, src_fmt: str, fmt: str, name: str,
                      scene_name: str | None) -> None:
        """Store the clip of `job_id` as `name` in `fmt` unless it is there already;
        raises ConversionError when it cannot."""
        args = (job_id, prefix, src_fmt, fmt, name, scene_name)
        if fmt != "mp4":
            failure = await run_in_threadpool(convert_stored_clip, storage, *args)
        else:
            async with self._renders:
                if await run_in_threadpool(storage.exists, job_id, name):  # rendered while this one waited
                    return
                try:
                    failure = await asyncio.get_running_loop().run_in_executor(
                        self._render_pool(), _convert_in_child, *args)
                except BrokenProcessPool:  # the child died (killed, out of memory): a fresh one next time
                    log.warning("the MP4 render process of job %s died; restarting it on the next render", job_id)
                    self._pool = None
                    failure = (500, "the MP4 render process died; try again")
        if failure is not None:
            raise ConversionError(*failure)

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=False, cancel_futures=True)
            self._pool = None
