"""Result storage: one interface, a local-filesystem implementation.

Objects are addressed by (job_id, name); `name` may contain "/" (e.g.
"1-3fa2c0de/clip.npz"). Nothing can be read or written outside the root.
An S3 implementation (later) implements the same methods; `url()` will return a
presigned URL there, `path()` None.
"""
from __future__ import annotations

import os
import re
import shutil
import tempfile
from abc import ABC, abstractmethod
from pathlib import Path
from typing import Iterator

from services.config import Settings, get_settings

_JOB_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_\-]{0,127}$")
_NAME_PART = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.\-]{0,127}$")


def result_name(attempt_token: str, fmt: str) -> str:
    """Object name of a job's clip in one format; each attempt writes under its own
    token and the job record names the token of the completion that won."""
    return f"{attempt_token}/clip.{fmt}"


class StorageError(Exception):
    pass


class ObjectNotFound(StorageError, FileNotFoundError):
    pass


def _check_job_id(job_id: str) -> str:
    if not isinstance(job_id, str) or not _JOB_ID.match(job_id):
        raise StorageError(f"invalid job id {job_id!r}")
    return job_id


def _check_name(name: str) -> str:
    if not isinstance(name, str) or not name:
        raise StorageError("object name must be a non-empty string")
    parts = name.split("/")
    if len(parts) > 4 or not all(_NAME_PART.match(p) and p not in (".", "..") for p in parts):
        raise StorageError(f"invalid object name {name!r}")
    return name


class Storage(ABC):
    @abstractmethod
    def put(self, job_id: str, name: str, data: bytes) -> None: ...

    @abstractmethod
    def get(self, job_id: str, name: str) -> bytes: ...

    @abstractmethod
    def exists(self, job_id: str, name: str) -> bool: ...

    @abstractmethod
    def list(self, job_id: str) -> list[str]: ...

    @abstractmethod
    def delete(self, job_id: str, name: str | None = None) -> None:
        """Delete one object, or every object of the job when name is None."""

    @abstractmethod
    def iter_jobs(self) -> Iterator[tuple[str, float]]:
        """(job id, last modification as epoch seconds) of every stored job."""

    def path(self, job_id: str, name: str) -> Path | None:
        """A local file path for the object when the backend has one."""
        return None

    def url(self, job_id: str, name: str) -> str | None:
        """A URL clients can fetch directly (e.g. presigned S3), when available."""
        return None


class LocalStorage(Storage):
    def __init__(self, root: str | os.PathLike):
        self.root = Path(root).resolve()

    def _job_dir(self, job_id: str) -> Path:
        return self.root / _check_job_id(job_id)

    def _resolve(self, job_id: str, name: str) -> Path:
        p = (self._job_dir(job_id) / _check_name(name)).resolve()
        # Belt and braces on top of the name checks: symlinks must not lead out.
        if self.root != p and self.root not in p.parents:
            raise StorageError(f"object {name!r} resolves outside the storage root")
        return p

    def put(self, job_id: str, name: str, data: bytes) -> None:
        if not isinstance(data, (bytes, bytearray, memoryview)):
            raise StorageError(f"data for {name!r} must be bytes, got {type(data).__name__}")
        dest = self._resolve(job_id, name)
        dest.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=dest.parent)
        try:
            with os.fdopen(fd, "wb") as f:
                f.write(data)
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, dest)  # readers never see half a file
        except BaseException:
            try:
                os.unlink(tmp)
            except FileNotFoundError:
                pass
            raise

    def get(self, job_id: str, name: str) -> bytes:
        p = self._resolve(job_id, name)
        try:
            return p.read_bytes()
        except (FileNotFoundError, IsADirectoryError, NotADirectoryError):
            raise ObjectNotFound(f"{job_id}/{name}") from None

    def exists(self, job_id: str, name: str) -> bool:
        return self._resolve(job_id, name).is_file()

    def list(self, job_id: str) -> list[str]:
        d = self._job_dir(job_id)
        if not d.is_dir():
            return []
        return sorted(
            p.relative_to(d).as_posix()
            for p in d.rglob("*")
            if p.is_file() and not p.name.startswith(".tmp-")
        )

    def delete(self, job_id: str, name: str | None = None) -> None:
        if name is None:
            d = self._job_dir(job_id)
            if d.is_dir():
                shutil.rmtree(d, ignore_errors=True)
            return
        p = self._resolve(job_id, name)
        try:
            p.unlink()
        except FileNotFoundError:
            return
        # Remove now-empty parent folders up to the job folder.
        job_dir = self._job_dir(job_id)
        parent = p.parent
        while parent != job_dir and job_dir in parent.parents:
            try:
                parent.rmdir()
            except OSError:
                break
            parent = parent.parent

    def path(self, job_id: str, name: str) -> Path | None:
        p = self._resolve(job_id, name)
        return p if p.is_file() else None

    def iter_jobs(self) -> Iterator[tuple[str, float]]:
        if not self.root.is_dir():
            return
        for d in self.root.iterdir():
            if d.is_dir() and not d.is_symlink() and _JOB_ID.match(d.name):
                try:
                    newest = max([d.stat().st_mtime] + [p.stat().st_mtime for p in d.rglob("*")])
                except FileNotFoundError:  # deleted meanwhile
                    continue
                yield d.name, newest


def get_storage(settings: Settings | None = None) -> Storage:
    settings = settings or get_settings()
    target = settings.storage_dir
    if target.startswith("s3://"):
        raise NotImplementedError("S3 storage is not implemented yet; use a local directory")
    return LocalStorage(target)
