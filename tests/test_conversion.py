"""The API's clip conversions (api/conversion.py): MP4s are rendered in a child
process of the API process, so a render does not hold the API's GIL, and a child that
dies answers that one request with a 500 and is replaced for the next."""
from __future__ import annotations

import asyncio
import os
import signal
import threading
import time

import pytest

from api.conversion import ClipConverter, ConversionError
from services.config import Settings
from services.storage import LocalStorage, result_name
from test_exports import walking_clip

JOB = "0123456789abcdef01234567"
PREFIX = "a1"


@pytest.fixture
def stored(tmp_path):
    storage = LocalStorage(tmp_path / "results")
    storage.put(JOB, result_name(PREFIX, "npz"), walking_clip(45).to_npz_bytes())
    return storage, Settings(storage_dir=str(tmp_path / "results"))


@pytest.fixture
def converter(stored):
    converter = ClipConverter(stored[1])
    yield converter
    converter.close()


def _convert(converter, storage, fmt: str, name: str):
    return asyncio.run(converter.convert(storage, JOB, PREFIX, "npz", fmt, name, None))


def test_an_mp4_is_rendered_in_a_niced_child_process_and_bvh_in_this_one(stored, converter):
    storage = stored[0]
    _convert(converter, storage, "mp4", "clip.noscene.mp4")
    assert storage.get(JOB, "clip.noscene.mp4")[4:8] == b"ftyp"
    children = list(converter._pool._processes.values())
    assert len(children) == 1 and children[0].pid != os.getpid() and children[0].is_alive()
    own = os.getpriority(os.PRIO_PROCESS, 0)
    assert os.getpriority(os.PRIO_PROCESS, children[0].pid) >= min(own + 10, 19)  # 19: the nicest there is
    _convert(converter, storage, "bvh", "clip.noscene.bvh")
    assert storage.get(JOB, "clip.noscene.bvh").startswith(b"HIERARCHY")


def test_a_missing_clip_is_a_404_not_a_500(stored, converter):
    with pytest.raises(ConversionError) as err:
        asyncio.run(converter.convert(stored[0], JOB, "other", "npz", "mp4", "x.mp4", None))
    assert err.value.status == 404


def test_a_render_process_that_dies_fails_that_request_and_the_next_render_works(stored, converter):
    storage = stored[0]

    def kill_the_child():
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            pool = converter._pool
            procs = list(pool._processes.values()) if pool is not None and pool._processes else []
            if procs:
                time.sleep(0.2)  # starting up or rendering: either way it dies mid-request
                os.kill(procs[0].pid, signal.SIGKILL)
                return
            time.sleep(0.01)

    killer = threading.Thread(target=kill_the_child)
    killer.start()
    with pytest.raises(ConversionError) as err:
        _convert(converter, storage, "mp4", "clip.noscene.mp4")
    killer.join()
    assert err.value.status == 500 and "died" in str(err.value)
    assert not storage.exists(JOB, "clip.noscene.mp4")
    _convert(converter, storage, "mp4", "clip.noscene.mp4")
    assert storage.exists(JOB, "clip.noscene.mp4")
