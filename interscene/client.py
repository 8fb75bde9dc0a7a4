"""Python client of the InterScene REST API (httpx), typed with the server's own
pydantic models (services.schemas).

    from interscene.client import Client

    with Client("http://localhost:8000", api_key="...") as c:
        job = c.submit("examples/two_chairs/scene.json", {"actions": [{"do": "idle", "seconds": 1}]})
        rec = c.wait(job.id, timeout=600, progress=lambda r: print(r.status, r.progress))
        c.download(job.id, "npz", "out/")

`AsyncClient` has the same methods as coroutines. Scenes and instructions may be
models, dicts, JSON strings or paths to JSON files. Errors are `APIError`
subclasses carrying the HTTP status, the server's detail and, for 422, the field
errors (`FieldError(loc, msg, type)`); a 429 is `QuotaExceeded` with `retry_after`.

`wait` follows the job's Server-Sent Events (`/v1/jobs/{id}/events`) where the
server has them, and otherwise polls with backoff (0.2 s doubling to 2 s).
"""
from __future__ import annotations

import asyncio
import hashlib
import hmac
import json
import os
import time
from pathlib import Path
from typing import Any, Callable, Mapping

import httpx
from pydantic import BaseModel

from services.schemas import (
    BatchRecord,
    FieldError,
    JobOptions,
    JobRecord,
    JobSubmitted,
    SeedRange,
    UsageRecord,
)

__all__ = ["Client", "AsyncClient", "APIError", "InvalidRequest", "Unauthorized", "NotFound", "Conflict",
           "QuotaExceeded", "ServerError", "WaitTimeout", "verify_signature", "webhook_secret",
           "JobRecord", "BatchRecord", "UsageRecord", "FieldError"]

POLL_START_S = 0.2
POLL_MAX_S = 2.0
FINISHED = ("succeeded", "failed", "canceled")


# ---------------------------------------------------------------------------
# Errors
# ---------------------------------------------------------------------------


class APIError(Exception):
    """An error answer of the API: `status`, `detail` (the server's message or
    list) and `errors` (field errors of a 422, else [])."""

    def __init__(self, status: int, detail: Any, errors: list[FieldError] | None = None, body: Any = None):
        self.status = status
        self.detail = detail
        self.errors = errors or []
        self.body = body
        if self.errors:
            msg = "; ".join(f"{'.'.join(map(str, e.loc)) or '(body)'}: {e.msg}" for e in self.errors)
        else:
            msg = str(detail)
        super().__init__(f"HTTP {status}: {msg}")


class InvalidRequest(APIError):
    """422: the input was rejected; `errors` says where and why."""


class Unauthorized(APIError):
    """401: missing or wrong API key."""


class NotFound(APIError):
    """404: unknown or expired job/batch, or a clip that is not there (yet)."""


class Conflict(APIError):
    """409: e.g. an Idempotency-Key reused with another body, a clip of a canceled job."""


class QuotaExceeded(APIError):
    """429: over a quota. `retry_after` is the server's Retry-After in seconds;
    `limit` names the limit (max_queued, sim_seconds_per_day)."""

    def __init__(self, status, detail, errors=None, body=None, retry_after: float | None = None):
        super().__init__(status, detail, errors, body)
        self.retry_after = retry_after
        self.limit = body.get("limit") if isinstance(body, dict) else None


class ServerError(APIError):
    """5xx."""


class WaitTimeout(TimeoutError):
    """wait() ran out of time; `record` is the last JobRecord seen."""

    def __init__(self, job_id: str, timeout: float, record: JobRecord | None):
        super().__init__(f"job {job_id} not finished after {timeout:g} s"
                         + (f" (status {record.status.value})" if record else ""))
        self.job_id, self.timeout, self.record = job_id, timeout, record


def _error(r: httpx.Response) -> APIError:
    try:
        body = r.json()
    except ValueError:
        body = r.text
    detail = body.get("detail") if isinstance(body, dict) else body
    errors: list[FieldError] = []
    if isinstance(detail, list):
        for d in detail:
            if isinstance(d, dict) and "loc" in d:
                errors.append(FieldError(loc=list(d.get("loc") or []), msg=str(d.get("msg", "")),
                                         type=str(d.get("type", "value_error"))))
    s = r.status_code
    if s == 429:
        ra = r.headers.get("retry-after")
        try:
            retry = float(ra) if ra is not None else None
        except ValueError:
            retry = None
        return QuotaExceeded(s, detail, errors, body, retry_after=retry)
    cls = {401: Unauthorized, 403: Unauthorized, 404: NotFound, 409: Conflict, 422: InvalidRequest}.get(s)
    if cls is None:
        cls = ServerError if s >= 500 else APIError
    return cls(s, detail, errors, body)


def _no_such_route(err: APIError) -> bool:
    """A 404/405 from the framework (no such endpoint), not from a handler."""
    return err.status in (404, 405) and str(err.detail) in ("Not Found", "Method Not Allowed")


def _check(r: httpx.Response) -> httpx.Response:
    if r.status_code >= 400:
        raise _error(r)
    return r


# ---------------------------------------------------------------------------
# Webhook helpers (for receivers)
# ---------------------------------------------------------------------------


def webhook_secret(api_key: str) -> str:
    """The secret the server signs your webhooks with when its operator configured
    none for your key (INTERSCENE_WEBHOOK_SECRETS / INTERSCENE_WEBHOOK_SECRET)."""
    return hmac.new(api_key.encode(), b"interscene-webhook-v1", hashlib.sha256).hexdigest()


def verify_signature(secret: str | bytes, body: bytes, header: str | None) -> bool:
    """Check the X-Interscene-Signature header ("sha256=<hex>") of a webhook POST
    against its raw body."""
    if not header:
        return False
    key = secret.encode() if isinstance(secret, str) else secret
    want = "sha256=" + hmac.new(key, body, hashlib.sha256).hexdigest()
    return hmac.compare_digest(want, header.strip())


class WebhookInbox:
    """Receiver-side handling of webhook POSTs: checks the signature (when given a
    secret) and drops repeats of a delivery. Delivery is at-least-once: a worker that
    dies between its POST and recording it posts again with the same
    X-Interscene-Delivery id, which this remembers (the last `remember` ids).

        inbox = WebhookInbox(secret=webhook_secret(api_key))
        record = inbox.accept(request.headers, raw_body)  # None: a repeat, ignore it
    """

    def __init__(self, secret: str | bytes | None = None, remember: int = 100_000):
        import collections
        import threading

        self.secret = secret
        self.remember = remember
        self._seen: collections.OrderedDict[str, None] = collections.OrderedDict()
        self._lock = threading.Lock()
        self.repeats = 0

    def accept(self, headers, body: bytes) -> dict | None:
        """The record (parsed JSON) of a new delivery; None for a repeat. Raises
        ValueError for a bad signature or a POST without a delivery id."""
        get = {k.lower(): v for k, v in dict(headers).items()}.get
        if self.secret is not None and not verify_signature(self.secret, body, get("x-interscene-signature")):
            raise ValueError("bad or missing X-Interscene-Signature")
        delivery = get("x-interscene-delivery")
        if not delivery:
            raise ValueError("missing X-Interscene-Delivery")
        with self._lock:
            if delivery in self._seen:
                self._seen.move_to_end(delivery)
                self.repeats += 1
                return None
            self._seen[delivery] = None
            if len(self._seen) > self.remember:
                self._seen.popitem(last=False)
        return json.loads(body)


# ---------------------------------------------------------------------------
# Building request bodies
# ---------------------------------------------------------------------------


def _as_json(v: Any, what: str) -> Any:
    """A model, dict, JSON text or path to a JSON file -> plain JSON data."""
    if isinstance(v, BaseModel):
        return v.model_dump(mode="json", exclude_none=True)
    if isinstance(v, Path) or (isinstance(v, str) and not v.lstrip().startswith(("{", "["))):
        p = Path(v)
        try:
            return json.loads(p.read_text())
        except FileNotFoundError:
            raise FileNotFoundError(f"{what}: no such file {str(p)!r}") from None
    if isinstance(v, str):
        return json.loads(v)
    if isinstance(v, Mapping):
        return dict(v)
    raise TypeError(f"{what} must be a model, a dict, JSON text or a path, got {type(v).__name__}")


def _options(options: Any) -> dict | None:
    if options is None:
        return None
    if isinstance(options, JobOptions):
        return options.model_dump(mode="json", exclude_none=True)
    return dict(options)


def job_body(scene, instruction, options=None, metadata=None, callback_url=None) -> dict:
    body: dict[str, Any] = {"scene": _as_json(scene, "scene"), "instruction": _as_json(instruction, "instruction")}
    opts = _options(options)
    if opts is not None:
        body["options"] = opts
    if metadata is not None:
        body["metadata"] = metadata
    if callback_url is not None:
        body["callback_url"] = callback_url
    return body


def batch_body(scene, instructions, seeds=None, options=None, metadata=None, callback_url=None) -> dict:
    if isinstance(instructions, (list, tuple)):
        ins_key, ins = "instructions", [_as_json(i, "instruction") for i in instructions]
    else:
        ins_key, ins = "instruction", _as_json(instructions, "instruction")
    body: dict[str, Any] = {"scene": _as_json(scene, "scene"), ins_key: ins}
    if seeds is not None:
        if isinstance(seeds, SeedRange):
            seeds = seeds.model_dump()
        elif isinstance(seeds, range):
            if seeds.step != 1:
                seeds = list(seeds)
            else:
                seeds = {"start": seeds.start, "count": len(seeds)}
        elif not isinstance(seeds, Mapping):
            seeds = list(seeds)
        body["seeds"] = seeds
    opts = _options(options)
    if opts is not None:
        body["options"] = opts
    if metadata is not None:
        body["metadata"] = metadata
    if callback_url is not None:
        body["callback_url"] = callback_url
    return body


def _headers(idempotency_key: str | None) -> dict:
    return {"Idempotency-Key": idempotency_key} if idempotency_key else {}


def _target(job_id: str, fmt: str, path: str | os.PathLike | None) -> Path:
    if path is None:
        return Path(f"{job_id}.{fmt}")
    p = Path(path)
    if p.is_dir() or str(path).endswith(("/", os.sep)):
        p.mkdir(parents=True, exist_ok=True)
        return p / f"{job_id}.{fmt}"
    p.parent.mkdir(parents=True, exist_ok=True)
    return p


class _SSEParser:
    """Server-Sent Events, one line at a time: `feed(line)` returns a JobRecord when
    a "status" event is complete, raises _SSEProblem on a "problem" event."""

    def __init__(self):
        self.event, self.data = None, []

    def feed(self, line: str) -> JobRecord | None:
        if line == "":
            event, data = self.event, self.data
            self.event, self.data = None, []
            if event == "status" and data:
                return JobRecord.model_validate_json("\n".join(data))
            if event == "problem" and data:
                raise _SSEProblem("\n".join(data))
            return None
        if line.startswith(":"):
            return None
        name, _, value = line.partition(":")
        value = value[1:] if value.startswith(" ") else value
        if name == "event":
            self.event = value
        elif name == "data":
            self.data.append(value)
        return None


class _SSEProblem(Exception):
    pass


class _Progress:
    """Calls `progress(record)` when the status or progress changed."""

    def __init__(self, fn):
        self.fn = fn
        self.last = None

    def __call__(self, rec: JobRecord) -> None:
        key = (rec.status, round(rec.progress, 3))
        if self.fn is not None and key != self.last:
            self.last = key
            self.fn(rec)


# ---------------------------------------------------------------------------
# Sync client
# ---------------------------------------------------------------------------


class Client:
    """Synchronous client. `base_url` like "http://localhost:8000"; `api_key`
    defaults to $INTERSCENE_API_KEY."""

    def __init__(self, base_url: str = "http://127.0.0.1:8000", api_key: str | None = None, *,
                 timeout: float = 30.0, transport: httpx.BaseTransport | None = None, use_sse: bool = True):
        api_key = api_key if api_key is not None else os.environ.get("INTERSCENE_API_KEY") or None
        headers = {"User-Agent": "interscene-client/1"}
        if api_key:
            headers["Authorization"] = f"Bearer {api_key}"
        self.use_sse = use_sse
        self._http = httpx.Client(base_url=base_url.rstrip("/"), headers=headers, timeout=timeout,
                                  transport=transport, follow_redirects=True)

    def close(self) -> None:
        self._http.close()

    def __enter__(self) -> "Client":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # --- jobs -------------------------------------------------------------------
    def submit(self, scene, instruction, options=None, metadata=None, idempotency_key: str | None = None,
               callback_url: str | None = None) -> JobSubmitted:
        r = _check(self._http.post("/v1/jobs", json=job_body(scene, instruction, options, metadata, callback_url),
                                   headers=_headers(idempotency_key)))
        return JobSubmitted.model_validate(r.json())

    def get(self, job_id: str) -> JobRecord:
        return JobRecord.model_validate(_check(self._http.get(f"/v1/jobs/{job_id}")).json())

    def cancel(self, job_id: str) -> JobRecord:
        return JobRecord.model_validate(_check(self._http.delete(f"/v1/jobs/{job_id}")).json())

    def wait(self, job_id: str, timeout: float | None = None,
             progress: Callable[[JobRecord], None] | None = None) -> JobRecord:
        """Block until the job finished (any final status) and return its record.
        `progress(record)` is called whenever status or progress changes. Raises
        WaitTimeout after `timeout` seconds (None: no limit)."""
        deadline = None if timeout is None else time.monotonic() + timeout
        report = _Progress(progress)
        rec = None
        if self.use_sse:
            rec = self._wait_sse(job_id, deadline, report)
            if rec is not None and rec.status.finished:
                return rec
        delay = POLL_START_S
        while True:
            rec = self.get(job_id)
            report(rec)
            if rec.status.finished:
                return rec
            if deadline is not None and time.monotonic() >= deadline:
                raise WaitTimeout(job_id, timeout, rec)
            pause = delay if deadline is None else max(0.0, min(delay, deadline - time.monotonic()))
            time.sleep(pause)
            delay = min(delay * 2, POLL_MAX_S)

    def _wait_sse(self, job_id: str, deadline: float | None, report) -> JobRecord | None:
        """Follow the events stream until the job finishes; None (fall back to polling)
        when the server has no such stream or it broke."""
        rec = None
        while deadline is None or time.monotonic() < deadline:
            left = None if deadline is None else max(0.1, deadline - time.monotonic())
            try:
                with self._http.stream("GET", f"/v1/jobs/{job_id}/events",
                                       timeout=httpx.Timeout(10.0, read=min(left or 30.0, 30.0))) as r:
                    if r.status_code >= 400:
                        r.read()
                        err = _error(r)
                        if _no_such_route(err):
                            self.use_sse = False  # this server has no events stream
                            return rec
                        raise err
                    if "text/event-stream" not in r.headers.get("content-type", ""):
                        self.use_sse = False
                        return rec
                    parser = _SSEParser()
                    for line in r.iter_lines():
                        got = parser.feed(line)
                        if got is not None:
                            rec = got
                            report(rec)
                            if rec.status.finished:
                                return rec
                        if deadline is not None and time.monotonic() >= deadline:
                            return rec
            except (httpx.HTTPError, _SSEProblem):
                return rec
        return rec

    def download(self, job_id: str, format: str = "npz", path: str | os.PathLike | None = None) -> Path:
        """Save the job's clip in `format` to `path` (a file, or a folder: <job id>.<format>
        inside it; default the working directory). Follows a presigned-URL redirect."""
        dest = _target(job_id, format, path)
        tmp = dest.with_name(f".{dest.name}.part")
        with self._http.stream("GET", f"/v1/jobs/{job_id}/clip", params={"format": format}) as r:
            if r.status_code >= 400:
                r.read()
                raise _error(r)
            with open(tmp, "wb") as f:
                for chunk in r.iter_bytes():
                    f.write(chunk)
        os.replace(tmp, dest)
        return dest

    # --- batches ------------------------------------------------------------------
    def submit_batch(self, scene, instructions, seeds=None, options=None, metadata=None,
                     callback_url: str | None = None, idempotency_key: str | None = None) -> BatchRecord:
        """One job per instruction x seed. `instructions`: one instruction or a list;
        `seeds`: {start, count}, a range, a SeedRange or a list of ints."""
        r = _check(self._http.post("/v1/batches", json=batch_body(scene, instructions, seeds, options, metadata,
                                                                  callback_url),
                                   headers=_headers(idempotency_key)))
        return BatchRecord.model_validate(r.json())

    def get_batch(self, batch_id: str) -> BatchRecord:
        return BatchRecord.model_validate(_check(self._http.get(f"/v1/batches/{batch_id}")).json())

    def cancel_batch(self, batch_id: str) -> BatchRecord:
        return BatchRecord.model_validate(_check(self._http.delete(f"/v1/batches/{batch_id}")).json())

    def wait_batch(self, batch_id: str, timeout: float | None = None,
                   progress: Callable[[BatchRecord], None] | None = None) -> BatchRecord:
        deadline = None if timeout is None else time.monotonic() + timeout
        delay = POLL_START_S
        last = None
        while True:
            rec = self.get_batch(batch_id)
            if progress is not None and rec.counts != last:
                last = rec.counts
                progress(rec)
            if rec.status.value == "finished":
                return rec
            if deadline is not None and time.monotonic() >= deadline:
                raise TimeoutError(f"batch {batch_id} not finished after {timeout:g} s ({rec.counts})")
            time.sleep(delay)
            delay = min(delay * 2, POLL_MAX_S)

    # --- account ------------------------------------------------------------------
    def usage(self) -> UsageRecord:
        return UsageRecord.model_validate(_check(self._http.get("/v1/usage")).json())

    def webhook(self, job_id: str) -> dict:
        """The state of the job's webhook delivery."""
        return _check(self._http.get(f"/v1/jobs/{job_id}/webhook")).json()


# ---------------------------------------------------------------------------
# Async client
# ---------------------------------------------------------------------------


class AsyncClient:
    """The same API as Client, as coroutines (`async with AsyncClient(...) as c`)."""

    def __init__(self, base_url: str = "http://127.0.0.1:8000", api_key: str | None = None, *,
                 timeout: float = 30.0, transport: httpx.AsyncBaseTransport | None = None, use_sse: bool = True):
        api_key = api_key if api_key is not None else os.environ.get("INTERSCENE_API_KEY") or None
        headers = {"User-Agent": "interscene-client/1"}
        if api_key:
            headers["Authorization"] = f"Bearer {api_key}"
        self.use_sse = use_sse
        self._http = httpx.AsyncClient(base_url=base_url.rstrip("/"), headers=headers, timeout=timeout,
                                       transport=transport, follow_redirects=True)

    async def aclose(self) -> None:
        await self._http.aclose()

    async def __aenter__(self) -> "AsyncClient":
        return self

    async def __aexit__(self, *exc) -> None:
        await self.aclose()

    async def submit(self, scene, instruction, options=None, metadata=None, idempotency_key: str | None = None,
                     callback_url: str | None = None) -> JobSubmitted:
        r = _check(await self._http.post("/v1/jobs", json=job_body(scene, instruction, options, metadata,
                                                                   callback_url),
                                         headers=_headers(idempotency_key)))
        return JobSubmitted.model_validate(r.json())

    async def get(self, job_id: str) -> JobRecord:
        return JobRecord.model_validate(_check(await self._http.get(f"/v1/jobs/{job_id}")).json())

    async def cancel(self, job_id: str) -> JobRecord:
        return JobRecord.model_validate(_check(await self._http.delete(f"/v1/jobs/{job_id}")).json())

    async def wait(self, job_id: str, timeout: float | None = None,
                   progress: Callable[[JobRecord], None] | None = None) -> JobRecord:
        deadline = None if timeout is None else time.monotonic() + timeout
        report = _Progress(progress)
        if self.use_sse:
            rec = await self._wait_sse(job_id, deadline, report)
            if rec is not None and rec.status.finished:
                return rec
        delay = POLL_START_S
        while True:
            rec = await self.get(job_id)
            report(rec)
            if rec.status.finished:
                return rec
            if deadline is not None and time.monotonic() >= deadline:
                raise WaitTimeout(job_id, timeout, rec)
            pause = delay if deadline is None else max(0.0, min(delay, deadline - time.monotonic()))
            await asyncio.sleep(pause)
            delay = min(delay * 2, POLL_MAX_S)

    async def _wait_sse(self, job_id: str, deadline: float | None, report) -> JobRecord | None:
        rec = None
        while deadline is None or time.monotonic() < deadline:
            left = None if deadline is None else max(0.1, deadline - time.monotonic())
            try:
                async with self._http.stream("GET", f"/v1/jobs/{job_id}/events",
                                             timeout=httpx.Timeout(10.0, read=min(left or 30.0, 30.0))) as r:
                    if r.status_code >= 400:
                        await r.aread()
                        err = _error(r)
                        if _no_such_route(err):
                            self.use_sse = False
                            return rec
                        raise err
                    if "text/event-stream" not in r.headers.get("content-type", ""):
                        self.use_sse = False
                        return rec
                    parser = _SSEParser()
                    async for line in r.aiter_lines():
                        got = parser.feed(line)
                        if got is not None:
                            rec = got
                            report(rec)
                            if rec.status.finished:
                                return rec
                        if deadline is not None and time.monotonic() >= deadline:
                            return rec
            except (httpx.HTTPError, _SSEProblem):
                return rec
        return rec

    async def download(self, job_id: str, format: str = "npz", path: str | os.PathLike | None = None) -> Path:
        dest = _target(job_id, format, path)
        tmp = dest.with_name(f".{dest.name}.part")
        async with self._http.stream("GET", f"/v1/jobs/{job_id}/clip", params={"format": format}) as r:
            if r.status_code >= 400:
                await r.aread()
                raise _error(r)
            with open(tmp, "wb") as f:
                async for chunk in r.aiter_bytes():
                    f.write(chunk)
        os.replace(tmp, dest)
        return dest

    async def submit_batch(self, scene, instructions, seeds=None, options=None, metadata=None,
                           callback_url: str | None = None, idempotency_key: str | None = None) -> BatchRecord:
        r = _check(await self._http.post("/v1/batches", json=batch_body(scene, instructions, seeds, options,
                                                                        metadata, callback_url),
                                         headers=_headers(idempotency_key)))
        return BatchRecord.model_validate(r.json())

    async def get_batch(self, batch_id: str) -> BatchRecord:
        return BatchRecord.model_validate(_check(await self._http.get(f"/v1/batches/{batch_id}")).json())

    async def cancel_batch(self, batch_id: str) -> BatchRecord:
        return BatchRecord.model_validate(_check(await self._http.delete(f"/v1/batches/{batch_id}")).json())

    async def wait_batch(self, batch_id: str, timeout: float | None = None,
                         progress: Callable[[BatchRecord], None] | None = None) -> BatchRecord:
        deadline = None if timeout is None else time.monotonic() + timeout
        delay = POLL_START_S
        last = None
        while True:
            rec = await self.get_batch(batch_id)
            if progress is not None and rec.counts != last:
                last = rec.counts
                progress(rec)
            if rec.status.value == "finished":
                return rec
            if deadline is not None and time.monotonic() >= deadline:
                raise TimeoutError(f"batch {batch_id} not finished after {timeout:g} s ({rec.counts})")
            await asyncio.sleep(delay)
            delay = min(delay * 2, POLL_MAX_S)

    async def usage(self) -> UsageRecord:
        return UsageRecord.model_validate(_check(await self._http.get("/v1/usage")).json())

    async def webhook(self, job_id: str) -> dict:
        return _check(await self._http.get(f"/v1/jobs/{job_id}/webhook")).json()


# ---------------------------------------------------------------------------
# `interscene submit`
# ---------------------------------------------------------------------------


def submit_cli(scene: str, instruction: str, server: str | None = None, api_key: str | None = None, seed: int = 0,
               max_seconds: float | None = None, wait: bool = False, out_dir: str | None = None,
               formats: str = "npz,json", timeout: float | None = None, quiet: bool = False) -> int:
    """Submit SCENE INSTRUCTION to a server; prints the job id. With wait: follow it,
    then write OUTDIR/record.json and OUTDIR/clip.<format> per format (default
    OUTDIR ./<job id>). Exit codes: 0 succeeded (or submitted), 1 the job failed or
    was canceled (a partial clip is still downloaded), 2 bad input, 3 server or
    connection problem, 4 timed out waiting."""
    import sys

    err = sys.stderr
    server = server or os.environ.get("INTERSCENE_SERVER") or "http://127.0.0.1:8000"
    fmts = [f.strip() for f in formats.split(",") if f.strip()]
    options: dict[str, Any] = {"seed": seed, "formats": fmts}
    if max_seconds is not None:
        options["max_seconds"] = max_seconds
    try:
        with Client(server, api_key) as c:
            job = c.submit(scene, instruction, options)
            print(job.id, flush=True)
            if not wait:
                return 0
            last = [-1]

            def bar(rec: JobRecord) -> None:
                if quiet:
                    return
                pct = int(round(100 * rec.progress))
                if pct != last[0]:
                    last[0] = pct
                    n = pct * 30 // 100
                    err.write(f"\r{rec.status.value:>9} [{'#' * n}{'-' * (30 - n)}] {pct:3d}%")
                    err.flush()

            rec = c.wait(job.id, timeout=timeout, progress=bar)
            if not quiet and last[0] >= 0:
                err.write("\n")
            out = Path(out_dir) if out_dir else Path(job.id)
            out.mkdir(parents=True, exist_ok=True)
            (out / "record.json").write_text(rec.model_dump_json(indent=2) + "\n")
            got = []
            for fmt in fmts:
                if fmt in rec.formats:
                    c.download(job.id, fmt, out / f"clip.{fmt}")
                    got.append(f"clip.{fmt}")
            m = rec.metrics or {}
            print(f"{rec.status.value}: job {job.id}, {m.get('duration_s', '?')} s simulated; wrote "
                  f"{', '.join(['record.json'] + got)} to {out}", file=err)
            if rec.error:
                print(f"reason: {rec.error}", file=err)
            return 0 if rec.status.value == "succeeded" else 1
    except InvalidRequest as exc:
        for e in exc.errors or []:
            print(f"error: {'.'.join(map(str, e.loc))}: {e.msg}", file=err)
        if not exc.errors:
            print(f"error: {exc}", file=err)
        return 2
    except (FileNotFoundError, json.JSONDecodeError) as exc:
        print(f"error: {exc}", file=err)
        return 2
    except WaitTimeout as exc:
        print(f"\nerror: {exc}", file=err)
        return 4
    except (APIError, httpx.HTTPError) as exc:
        print(f"error: {exc}", file=err)
        return 3
