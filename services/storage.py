"""Result storage: one interface, a local filesystem and an S3-compatible backend.

Objects are addressed by (job_id, name); `name` may contain "/" (e.g.
"1-3fa2c0de/clip.npz"). Nothing can be read or written outside the root.

`get_storage(settings)` picks the backend: S3 when `INTERSCENE_S3_BUCKET` is set (or
`INTERSCENE_STORAGE_DIR` is "s3://bucket/prefix"), else the local directory
`INTERSCENE_STORAGE_DIR`. S3 objects are `<prefix><job id>/<name>`; the endpoint is
`INTERSCENE_S3_ENDPOINT_URL` (MinIO, Ceph, ...; empty for AWS), the region
`INTERSCENE_S3_REGION`, credentials boto3's usual chain (AWS_ACCESS_KEY_ID /
AWS_SECRET_ACCESS_KEY / AWS_SESSION_TOKEN, a profile, an instance role).
`path()` is a local file (local backend only); `url()` a presigned GET URL (S3 with
`INTERSCENE_S3_PRESIGN=1`, valid `INTERSCENE_S3_PRESIGN_TTL_S`), which the clip
endpoint answers with a 307 redirect; otherwise the API streams the object itself.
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
# Where shared artefacts live (e.g. a mesh's convex hulls, by content hash), beside
# the job folders: no job id can be this name, so result sweeps never touch it.
SHARED_AREA = "_shared"


def scene_name(attempt_token: str) -> str:
    """Object name of the scene a job's clip was made in, stored beside the clip."""
    return f"{attempt_token}/scene.json"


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

    # Shared artefacts: content-addressed files every worker may reuse (a mesh's
    # convex hulls), kept in SHARED_AREA apart from job results.
    def put_shared(self, name: str, data: bytes) -> None:
        raise NotImplementedError(f"{type(self).__name__} keeps no shared artefacts")

    def get_shared(self, name: str) -> bytes | None:
        """The shared artefact `name`, or None when there is none."""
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
        self._write(self._resolve(job_id, name), name, data)

    def put_shared(self, name: str, data: bytes) -> None:
        self._write(self.root / SHARED_AREA / _check_name(name), name, data)

    def get_shared(self, name: str) -> bytes | None:
        try:
            return (self.root / SHARED_AREA / _check_name(name)).read_bytes()
        except (FileNotFoundError, IsADirectoryError, NotADirectoryError):
            return None

    @staticmethod
    def _write(dest: Path, name: str, data: bytes) -> None:
        if not isinstance(data, (bytes, bytearray, memoryview)):
            raise StorageError(f"data for {name!r} must be bytes, got {type(data).__name__}")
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


class S3Storage(Storage):
    """Objects in an S3-compatible bucket under `prefix` (boto3; one client per
    instance, thread-safe)."""

    def __init__(self, bucket: str, prefix: str = "", *, endpoint_url: str | None = None,
                 region: str | None = None, presign: bool = False, presign_ttl_s: int = 3600, client=None):
        if not bucket:
            raise StorageError("an S3 bucket name is required")
        self.bucket = bucket
        self.prefix = prefix.strip("/") + "/" if prefix.strip("/") else ""
        self.presign = presign
        self.presign_ttl_s = int(presign_ttl_s)
        if client is None:
            import boto3
            from botocore.config import Config

            client = boto3.session.Session().client(
                "s3", endpoint_url=endpoint_url or None, region_name=region or None,
                config=Config(retries={"max_attempts": 4, "mode": "standard"}, connect_timeout=5, read_timeout=30,
                              s3={"addressing_style": "path"} if endpoint_url else None))
        self.s3 = client

    def _key(self, job_id: str, name: str | None = None) -> str:
        base = f"{self.prefix}{_check_job_id(job_id)}/"
        return base if name is None else base + _check_name(name)

    @staticmethod
    def _missing(exc) -> bool:
        code = str(getattr(exc, "response", {}).get("Error", {}).get("Code", ""))
        return code in ("404", "NoSuchKey", "NotFound")

    def put(self, job_id: str, name: str, data: bytes) -> None:
        if not isinstance(data, (bytes, bytearray, memoryview)):
            raise StorageError(f"data for {name!r} must be bytes, got {type(data).__name__}")
        self.s3.put_object(Bucket=self.bucket, Key=self._key(job_id, name), Body=bytes(data))

    def put_shared(self, name: str, data: bytes) -> None:
        self.s3.put_object(Bucket=self.bucket, Key=f"{self.prefix}{SHARED_AREA}/{_check_name(name)}", Body=bytes(data))

    def get_shared(self, name: str) -> bytes | None:
        from botocore.exceptions import ClientError

        try:
            obj = self.s3.get_object(Bucket=self.bucket, Key=f"{self.prefix}{SHARED_AREA}/{_check_name(name)}")
        except ClientError as exc:
            if self._missing(exc):
                return None
            raise
        with obj["Body"] as body:
            return body.read()

    def get(self, job_id: str, name: str) -> bytes:
        from botocore.exceptions import ClientError

        try:
            obj = self.s3.get_object(Bucket=self.bucket, Key=self._key(job_id, name))
        except ClientError as exc:
            if self._missing(exc):
                raise ObjectNotFound(f"{job_id}/{name}") from None
            raise
        with obj["Body"] as body:
            return body.read()

    def exists(self, job_id: str, name: str) -> bool:
        from botocore.exceptions import ClientError

        try:
            self.s3.head_object(Bucket=self.bucket, Key=self._key(job_id, name))
            return True
        except ClientError as exc:
            if self._missing(exc):
                return False
            raise

    def _objects(self, prefix: str) -> Iterator[dict]:
        for page in self.s3.get_paginator("list_objects_v2").paginate(Bucket=self.bucket, Prefix=prefix):
            yield from page.get("Contents", []) or []

    def list(self, job_id: str) -> list[str]:
        base = self._key(job_id)
        return sorted(o["Key"][len(base):] for o in self._objects(base))

    def delete(self, job_id: str, name: str | None = None) -> None:
        if name is not None:
            self.s3.delete_object(Bucket=self.bucket, Key=self._key(job_id, name))
            return
        keys = [{"Key": o["Key"]} for o in self._objects(self._key(job_id))]
        for i in range(0, len(keys), 1000):
            self.s3.delete_objects(Bucket=self.bucket, Delete={"Objects": keys[i:i + 1000], "Quiet": True})

    def iter_jobs(self) -> Iterator[tuple[str, float]]:
        newest: dict[str, float] = {}
        for o in self._objects(self.prefix):
            job_id, sep, _ = o["Key"][len(self.prefix):].partition("/")
            if sep and _JOB_ID.match(job_id):
                t = o["LastModified"].timestamp()
                newest[job_id] = max(newest.get(job_id, 0.0), t)
        yield from newest.items()

    def url(self, job_id: str, name: str) -> str | None:
        if not self.presign:
            return None
        return self.s3.generate_presigned_url("get_object", Params={"Bucket": self.bucket,
                                                                   "Key": self._key(job_id, name)},
                                              ExpiresIn=self.presign_ttl_s)


def get_storage(settings: Settings | None = None) -> Storage:
    settings = settings or get_settings()
    target = settings.storage_dir
    bucket, prefix = settings.s3_bucket, settings.s3_prefix
    if target.startswith("s3://"):
        b, _, p = target[len("s3://"):].partition("/")
        bucket, prefix = bucket or b, prefix or p
    if bucket:
        return S3Storage(bucket, prefix, endpoint_url=settings.s3_endpoint_url or None,
                         region=settings.s3_region or None, presign=settings.s3_presign,
                         presign_ttl_s=settings.s3_presign_ttl_s)
    return LocalStorage(target)
