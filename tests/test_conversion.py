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


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/status") as f:
            return "\nState:\tZ" not in f.read()  # a zombie has exited; only its parent's reaping is left
    except FileNotFoundError:
        return False


def test_the_render_process_exits_when_the_api_process_is_killed(stored, tmp_path):
    """A render child outlives nothing: its API process SIGKILLed (out of memory, a
    supervisor's kill), it exits within a few seconds instead of waiting forever."""
    import subprocess
    import sys

    script = tmp_path / "api_process.py"
    script.write_text(
        "import os, signal\n"
        "from api.conversion import ClipConverter\n"
        "from services.config import Settings\n"
        "if __name__ == '__main__':  # the spawned child imports this file too\n"
        f"    converter = ClipConverter(Settings(storage_dir={str(tmp_path / 'results')!r}))\n"
        "    print(converter._render_pool().submit(os.getpid).result(timeout=60), flush=True)\n"
        "    os.kill(os.getpid(), signal.SIGKILL)\n")
    repo = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    log = tmp_path / "api_process.log"
    with open(log, "w") as f:  # a file, not a pipe: an orphaned child holding a pipe would hold up the read
        code = subprocess.run([sys.executable, str(script)], stdout=f, stderr=subprocess.STDOUT, timeout=120,
                              cwd=repo, env={**os.environ, "PYTHONPATH": repo}).returncode
    assert code == -signal.SIGKILL, log.read_text()
    child = int(log.read_text().split()[0])
    deadline = time.monotonic() + 10
    while _alive(child) and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not _alive(child), f"the render process {child} outlived its API process"
