"""The job queue on Redis Streams with one consumer group.

Layout (prefix P = settings.key_prefix):
  P:stream            stream of {"job": id} entries, consumer group "workers"
  P:job:<id>          hash: the job record (status, progress, attempts, ...)
  P:job:<id>:req      the validated JobRequest as JSON (deleted when the job finishes)
  P:jobs              sorted set of ids (score 0, ids are time-ordered) for listing
  P:idem:<sha256>     idempotency key -> "<job id> <request sha256>"
  P:stats             counters: submitted, finished:<status>

Delivery is at-least-once: a worker reads with XREADGROUP, renews its claim with
XCLAIM ... JUSTID while it works (the heartbeat), and acknowledges in the same Lua
script that stores the outcome. An entry whose worker died goes idle and is taken
over with XAUTOCLAIM. Every state change is one Lua script, so two workers racing on
the same job cannot both complete it: the first completion wins, a late one is told
it lost and drops its files.
"""
from __future__ import annotations

import hashlib
import json
import secrets
import threading
import time
from dataclasses import dataclass
from typing import Any

import redis

from services.config import Settings, get_settings
from services.schemas import JobRecord, JobRequest, JobStatus

GROUP = "workers"
FINISHED = ("succeeded", "failed", "canceled")


class IdempotencyConflict(Exception):
    """The Idempotency-Key was used before with a different request body."""

    def __init__(self, job_id: str):
        super().__init__(f"Idempotency-Key already used for job {job_id} with a different request")
        self.job_id = job_id


@dataclass(frozen=True)
class Delivery:
    entry_id: str
    job_id: str
    reclaimed: bool = False


@dataclass(frozen=True)
class TickState:
    owned: bool  # the worker still holds the stream entry
    status: str | None  # the job's status now (None: record gone)
    cancel: bool  # a user asked to cancel


_id_lock = threading.Lock()
_id_last = [0, 0]  # last ms, sequence within it


def new_job_id() -> str:
    """24 hex chars: ms timestamp, a per-process sequence, random. Ordered by
    creation time (strictly, within one process)."""
    with _id_lock:
        ms = int(time.time() * 1000)
        if ms <= _id_last[0]:
            ms = _id_last[0]
            _id_last[1] += 1
        else:
            _id_last[0], _id_last[1] = ms, 0
        seq = _id_last[1] & 0xFFFF
    return f"{ms:012x}{seq:04x}{secrets.token_hex(4)}"


# ---------------------------------------------------------------------------
# Lua scripts. KEYS/ARGV are documented at the top of each.
# ---------------------------------------------------------------------------

# Shared snippet: end a job. Needs locals job, req, stream, stats, group, now, ttl.
_LUA_END = """
local function end_job(job, req, stream, stats, group, outcome, now, ttl)
  redis.call('HSET', job, 'status', outcome, 'finished_at', now)
  redis.call('HDEL', job, 'cancel')
  local e = redis.call('HGET', job, 'entry')
  if e then
    redis.call('XACK', stream, group, e)
    redis.call('XDEL', stream, e)
  end
  redis.call('DEL', req)
  redis.call('EXPIRE', job, ttl)
  redis.call('HINCRBY', stats, 'finished:' .. outcome, 1)
end
"""

# KEYS: job, req, jobs, stream, idem ('' for none), stats
# ARGV: id, created_at, metadata_json, request_json, idem_ttl, request_hash, list_max
_LUA_SUBMIT = """
if KEYS[5] ~= '' then
  local existing = redis.call('GET', KEYS[5])
  if existing then return {0, existing} end
end
redis.call('HSET', KEYS[1], 'id', ARGV[1], 'status', 'queued', 'progress', '0',
           'created_at', ARGV[2], 'attempts', '0', 'metadata', ARGV[3])
redis.call('SET', KEYS[2], ARGV[4])
local entry = redis.call('XADD', KEYS[4], '*', 'job', ARGV[1])
redis.call('HSET', KEYS[1], 'entry', entry)
redis.call('ZADD', KEYS[3], 0, ARGV[1])
local n = redis.call('ZCARD', KEYS[3])
local keep = tonumber(ARGV[7])
if n > keep then redis.call('ZREMRANGEBYRANK', KEYS[3], 0, n - keep - 1) end
if KEYS[5] ~= '' then
  redis.call('SET', KEYS[5], ARGV[1] .. ' ' .. ARGV[6], 'EX', tonumber(ARGV[5]))
end
redis.call('HINCRBY', KEYS[6], 'submitted', 1)
return {1, ARGV[1]}
"""

# KEYS: job, req, stream, stats
# ARGV: group, entry, worker, now, max_attempts, ttl
# Returns {action, attempts}; action in run | missing | finished | stale | canceled | exhausted
_LUA_START = _LUA_END + """
local job, req, stream, stats = KEYS[1], KEYS[2], KEYS[3], KEYS[4]
local group, entry, worker, now = ARGV[1], ARGV[2], ARGV[3], ARGV[4]
local max_attempts, ttl = tonumber(ARGV[5]), tonumber(ARGV[6])
local st = redis.call('HGET', job, 'status')
local function drop()
  redis.call('XACK', stream, group, entry)
  redis.call('XDEL', stream, entry)
end
if not st then drop() return {'missing', 0} end
if st ~= 'queued' and st ~= 'running' then drop() return {'finished', 0} end
local cur = redis.call('HGET', job, 'entry')
if cur and cur ~= entry then drop() return {'stale', 0} end
if redis.call('HGET', job, 'cancel') == '1' then
  end_job(job, req, stream, stats, group, 'canceled', now, ttl)
  return {'canceled', 0}
end
if st == 'running' then
  -- reclaimed from a worker that stopped responding
  local prev = redis.call('HGET', job, 'worker') or '?'
  local n = redis.call('HGET', job, 'attempts') or '0'
  redis.call('HSET', job, 'last_error',
             'worker ' .. prev .. ' stopped responding during attempt ' .. n)
end
local attempts = redis.call('HINCRBY', job, 'attempts', 1)
if attempts > max_attempts then
  redis.call('HINCRBY', job, 'attempts', -1)
  local last = redis.call('HGET', job, 'last_error') or 'unknown error'
  redis.call('HSET', job, 'error', 'gave up after ' .. (attempts - 1) .. ' attempts; last error: ' .. last)
  end_job(job, req, stream, stats, group, 'failed', now, ttl)
  return {'exhausted', attempts - 1}
end
redis.call('HSET', job, 'status', 'running', 'worker', worker, 'progress', '0')
if not redis.call('HGET', job, 'started_at') then redis.call('HSET', job, 'started_at', now) end
return {'run', attempts}
"""

# KEYS: stream, job
# ARGV: group, worker, entry, renew ('1'/'0'), progress ('' = no update)
# Returns {owned 0/1, status or '', cancel 0/1}
_LUA_TICK = """
local p = redis.call('XPENDING', KEYS[1], ARGV[1], ARGV[3], ARGV[3], 1, ARGV[2])
local owned = 0
if #p > 0 then
  owned = 1
  if ARGV[4] == '1' then
    redis.call('XCLAIM', KEYS[1], ARGV[1], ARGV[2], 0, ARGV[3], 'JUSTID')
  end
end
local st = redis.call('HGET', KEYS[2], 'status') or ''
if owned == 1 and ARGV[5] ~= '' and st == 'running'
   and redis.call('HGET', KEYS[2], 'worker') == ARGV[2] then
  redis.call('HSET', KEYS[2], 'progress', ARGV[5])
end
local c = 0
if redis.call('HGET', KEYS[2], 'cancel') == '1' then c = 1 end
return {owned, st, c}
"""

# KEYS: job, req, stream, stats
# ARGV: group, entry, outcome, error ('' none), metrics_json ('' none),
#       formats_json, result_prefix, now, ttl
# Returns {won 0/1, final status}
_LUA_FINISH = _LUA_END + """
local job, req, stream, stats = KEYS[1], KEYS[2], KEYS[3], KEYS[4]
local group, entry = ARGV[1], ARGV[2]
local st = redis.call('HGET', job, 'status')
if not st or (st ~= 'queued' and st ~= 'running') then
  redis.call('XACK', stream, group, entry)
  return {0, st or ''}
end
local outcome = ARGV[3]
if outcome == 'succeeded' and redis.call('HGET', job, 'cancel') == '1' then
  outcome = 'canceled'
end
if ARGV[4] ~= '' then redis.call('HSET', job, 'error', ARGV[4]) else redis.call('HDEL', job, 'error') end
if ARGV[5] ~= '' then redis.call('HSET', job, 'metrics', ARGV[5]) end
if outcome ~= 'canceled' then
  redis.call('HSET', job, 'formats', ARGV[6], 'result_prefix', ARGV[7])
end
if outcome == 'succeeded' then redis.call('HSET', job, 'progress', '1') end
redis.call('XACK', stream, group, entry)
redis.call('XDEL', stream, entry)
end_job(job, req, stream, stats, group, outcome, ARGV[8], tonumber(ARGV[9]))
return {1, outcome}
"""

# KEYS: job, stream
# ARGV: group, entry, worker, last_error, count_attempt ('1'/'0')
# Returns the status after the call ('queued' when requeued).
_LUA_REQUEUE = """
local st = redis.call('HGET', KEYS[1], 'status')
if not st then
  redis.call('XACK', KEYS[2], ARGV[1], ARGV[2])
  return ''
end
if st ~= 'running' or redis.call('HGET', KEYS[1], 'worker') ~= ARGV[3]
   or redis.call('HGET', KEYS[1], 'entry') ~= ARGV[2] then
  return st
end
redis.call('XACK', KEYS[2], ARGV[1], ARGV[2])
redis.call('XDEL', KEYS[2], ARGV[2])
local e = redis.call('XADD', KEYS[2], '*', 'job', redis.call('HGET', KEYS[1], 'id'))
redis.call('HSET', KEYS[1], 'entry', e, 'status', 'queued', 'progress', '0')
redis.call('HDEL', KEYS[1], 'worker')
if ARGV[4] ~= '' then redis.call('HSET', KEYS[1], 'last_error', ARGV[4]) end
if ARGV[5] ~= '1' then redis.call('HINCRBY', KEYS[1], 'attempts', -1) end
return 'queued'
"""

# KEYS: job, req, stream, stats
# ARGV: group, now, ttl
# Returns 'missing' | 'canceled' | 'canceling' | <finished status>
_LUA_CANCEL = _LUA_END + """
local st = redis.call('HGET', KEYS[1], 'status')
if not st then return 'missing' end
if st == 'queued' then
  end_job(KEYS[1], KEYS[2], KEYS[3], KEYS[4], ARGV[1], 'canceled', ARGV[2], tonumber(ARGV[3]))
  return 'canceled'
end
if st == 'running' then
  redis.call('HSET', KEYS[1], 'cancel', '1')
  return 'canceling'
end
return st
"""


class _Keys:
    """Key names and argument building shared by the sync and async queues."""

    def _init_keys(self, settings: Settings) -> None:
        self.settings = settings
        p = settings.key_prefix
        self._p = p
        self.stream = f"{p}:stream"
        self.jobs_index = f"{p}:jobs"
        self.stats_key = f"{p}:stats"
        self._group_ready = False

    def job_key(self, job_id: str) -> str:
        return f"{self._p}:job:{job_id}"

    def req_key(self, job_id: str) -> str:
        return f"{self._p}:job:{job_id}:req"

    def idem_key(self, idempotency_key: str, client: str = "") -> str:
        h = hashlib.sha256(f"{client}\0{idempotency_key}".encode()).hexdigest()
        return f"{self._p}:idem:{h}"

    def _submit_call(self, request: JobRequest, idempotency_key: str | None, client: str):
        body = request.model_dump_json()
        body_hash = hashlib.sha256(body.encode()).hexdigest()
        job_id = new_job_id()
        idem = self.idem_key(idempotency_key, client) if idempotency_key else ""
        keys = [self.job_key(job_id), self.req_key(job_id), self.jobs_index, self.stream, idem,
                self.stats_key]
        args = [job_id, repr(time.time()),
                json.dumps(request.metadata) if request.metadata is not None else "",
                body, self.settings.idempotency_ttl_s, body_hash, self.settings.list_max_jobs]
        return keys, args, job_id, body_hash

    @staticmethod
    def _submit_result(res, job_id: str, body_hash: str) -> tuple[str, bool]:
        created, value = res
        if int(created) == 1:
            return job_id, True
        existing_id, _, existing_hash = value.partition(" ")
        if existing_hash != body_hash:
            raise IdempotencyConflict(existing_id)
        return existing_id, False

    def _cancel_call(self, job_id: str):
        return ([self.job_key(job_id), self.req_key(job_id), self.stream, self.stats_key],
                [GROUP, repr(time.time()), self.settings.finished_ttl_s])

    @staticmethod
    def _stats_result(raw: dict, length: int, pending: int) -> dict[str, Any]:
        return {"counters": {k: int(v) for k, v in raw.items()}, "stream_length": int(length),
                "pending": int(pending)}


def _list_page(batch: list[str], raws: list[dict], status, limit: int, out: list) -> tuple[list[str], str | None]:
    """Append matching records of one index batch to out. Returns (ids whose
    record expired, cursor when the page is full)."""
    gone = []
    for jid, raw in zip(batch, raws):
        if not raw:
            gone.append(jid)
            continue
        rec = record_from_hash(raw)
        if status is None or rec.status == status:
            out.append(rec)
            if len(out) == limit:
                return gone, jid
    return gone, None


class JobQueue(_Keys):
    """All job-state operations, for the API (submit/get/list/cancel) and the worker
    (fetch/start/tick/finish/requeue). Thread-safe (redis-py pools connections).
    The API's request handlers use AsyncJobQueue (same scripts, asyncio client)."""

    def __init__(self, client: redis.Redis | None = None, settings: Settings | None = None):
        self._init_keys(settings or get_settings())
        self.r = client or redis.Redis.from_url(
            self.settings.redis_url, decode_responses=True,
            socket_connect_timeout=5, socket_timeout=30, health_check_interval=30)
        self._submit = self.r.register_script(_LUA_SUBMIT)
        self._start = self.r.register_script(_LUA_START)
        self._tick = self.r.register_script(_LUA_TICK)
        self._finish = self.r.register_script(_LUA_FINISH)
        self._requeue = self.r.register_script(_LUA_REQUEUE)
        self._cancel = self.r.register_script(_LUA_CANCEL)
        self._claim_cursor = "0-0"

    # --- setup -----------------------------------------------------------------
    def ensure_group(self) -> None:
        if self._group_ready:
            return
        try:
            self.r.xgroup_create(self.stream, GROUP, id="0", mkstream=True)
        except redis.ResponseError as exc:
            if "BUSYGROUP" not in str(exc):
                raise
        self._group_ready = True

    def ping(self) -> bool:
        try:
            return bool(self.r.ping())
        except redis.RedisError:
            return False

    def close(self) -> None:
        self.r.close()

    # --- API side --------------------------------------------------------------
    def submit(self, request: JobRequest, idempotency_key: str | None = None,
               client: str = "") -> tuple[str, bool]:
        """Queue a validated request. Returns (job id, created). With an
        idempotency key already used for the same request, returns that job with
        created False; for a different request raises IdempotencyConflict."""
        self.ensure_group()
        keys, args, job_id, body_hash = self._submit_call(request, idempotency_key, client)
        return self._submit_result(self._submit(keys=keys, args=args), job_id, body_hash)

    def get_raw(self, job_id: str) -> dict[str, str]:
        return self.r.hgetall(self.job_key(job_id))

    def get(self, job_id: str) -> JobRecord | None:
        raw = self.get_raw(job_id)
        return record_from_hash(raw) if raw else None

    def list(self, limit: int = 50, cursor: str | None = None,
             status: JobStatus | None = None) -> tuple[list[JobRecord], str | None]:
        """Newest first. `cursor` is the last id of the previous page."""
        limit = max(1, min(int(limit), 500))
        out: list[JobRecord] = []
        start = f"({cursor}" if cursor else "+"
        while True:
            batch = self.r.zrange(self.jobs_index, start, "-", desc=True, bylex=True,
                                  offset=0, num=limit * 2 if status else limit)
            if not batch:
                return out, None
            pipe = self.r.pipeline(transaction=False)
            for jid in batch:
                pipe.hgetall(self.job_key(jid))
            gone, full = _list_page(batch, pipe.execute(), status, limit, out)
            if gone:
                self.r.zrem(self.jobs_index, *gone)  # expired records
            if full:
                return out, full
            start = f"({batch[-1]}"

    def cancel(self, job_id: str) -> str:
        """'missing' | 'canceled' (was queued) | 'canceling' (running; the worker will
        stop it) | the status of an already finished job."""
        keys, args = self._cancel_call(job_id)
        return self._cancel(keys=keys, args=args)

    def stats(self) -> dict[str, Any]:
        pipe = self.r.pipeline(transaction=False)
        pipe.hgetall(self.stats_key)
        pipe.xlen(self.stream)
        raw, length = pipe.execute()
        pending = 0
        try:
            pending = int(self.r.xpending(self.stream, GROUP)["pending"])
        except redis.ResponseError:
            pass
        return self._stats_result(raw, length, pending)


    # --- worker side -----------------------------------------------------------
    def fetch(self, consumer: str, block_ms: int | None = None) -> Delivery | None:
        """Next entry for this consumer: first an entry abandoned by a dead worker
        (idle longer than claim_min_idle_ms), else a new one (blocking)."""
        self.ensure_group()
        res = self.r.xautoclaim(self.stream, GROUP, consumer, self.settings.claim_min_idle_ms,
                                start_id=self._claim_cursor, count=1)
        self._claim_cursor = res[0] or "0-0"
        for entry_id, fields in res[1]:
            if fields and "job" in fields:
                return Delivery(entry_id, fields["job"], reclaimed=True)
            self.r.xack(self.stream, GROUP, entry_id)  # malformed entry: drop it
        block = self.settings.block_ms if block_ms is None else block_ms
        got = self.r.xreadgroup(GROUP, consumer, {self.stream: ">"}, count=1, block=block)
        for _stream, entries in got or []:
            for entry_id, fields in entries:
                if fields and "job" in fields:
                    return Delivery(entry_id, fields["job"])
                self.r.xack(self.stream, GROUP, entry_id)
        return None

    def start(self, d: Delivery, consumer: str) -> tuple[str, int]:
        """Mark the job running for this consumer. Returns (action, attempt number);
        only action 'run' means the caller should run it (the entry is already
        acknowledged for every other action)."""
        action, attempts = self._start(
            keys=[self.job_key(d.job_id), self.req_key(d.job_id), self.stream, self.stats_key],
            args=[GROUP, d.entry_id, consumer, repr(time.time()), self.settings.max_attempts,
                  self.settings.finished_ttl_s])
        return action, int(attempts)

    def load_request(self, job_id: str) -> str | None:
        return self.r.get(self.req_key(job_id))

    def tick(self, d: Delivery, consumer: str, progress: float | None = None,
             renew: bool = True) -> TickState:
        owned, st, cancel = self._tick(
            keys=[self.stream, self.job_key(d.job_id)],
            args=[GROUP, consumer, d.entry_id, "1" if renew else "0",
                  "" if progress is None else f"{min(max(progress, 0.0), 1.0):.4f}"])
        return TickState(bool(int(owned)), st or None, bool(int(cancel)))

    def finish(self, d: Delivery, outcome: str, *, error: str | None = None,
               metrics: dict | None = None, formats: list[str] | None = None,
               result_prefix: str = "") -> tuple[bool, str]:
        """Store the outcome if the job is not finished yet. Returns (won, final
        status); won False means another completion came first (drop your files).
        A 'succeeded' outcome becomes 'canceled' when a cancel was requested."""
        if outcome not in FINISHED:
            raise ValueError(f"bad outcome {outcome!r}")
        won, final = self._finish(
            keys=[self.job_key(d.job_id), self.req_key(d.job_id), self.stream, self.stats_key],
            args=[GROUP, d.entry_id, outcome, error or "",
                  json.dumps(metrics, default=str) if metrics is not None else "",
                  json.dumps(sorted(formats or [])), result_prefix, repr(time.time()),
                  self.settings.finished_ttl_s])
        return bool(int(won)), final

    def requeue(self, d: Delivery, consumer: str, last_error: str = "",
                count_attempt: bool = True) -> str:
        """Put a running job of this consumer back in the queue (retry, or shutdown
        with count_attempt False). Returns the job's status afterwards."""
        return self._requeue(keys=[self.job_key(d.job_id), self.stream],
                             args=[GROUP, d.entry_id, consumer, last_error[:2000],
                                   "1" if count_attempt else "0"])


def _ts(v: str | None) -> float | None:
    return float(v) if v not in (None, "") else None


def record_from_hash(raw: dict[str, str]) -> JobRecord:
    def js(name: str):
        v = raw.get(name)
        return json.loads(v) if v else None

    return JobRecord(
        id=raw["id"],
        status=JobStatus(raw.get("status", "queued")),
        progress=min(max(float(raw.get("progress") or 0.0), 0.0), 1.0),
        created_at=_ts(raw.get("created_at")) or 0.0,
        started_at=_ts(raw.get("started_at")),
        finished_at=_ts(raw.get("finished_at")),
        attempts=int(raw.get("attempts") or 0),
        error=raw.get("error") or None,
        metrics=js("metrics"),
        formats=js("formats") or [],
        metadata=js("metadata"),
        cancel_requested=raw.get("cancel") == "1",
    )


class AsyncJobQueue(_Keys):
    """The API-side operations on an asyncio Redis client (same Lua scripts and
    keys as JobQueue), so request handlers never block the event loop."""

    def __init__(self, client: "redis.asyncio.Redis | None" = None, settings: Settings | None = None):
        import redis.asyncio as aredis

        self._init_keys(settings or get_settings())
        self.r = client or aredis.Redis.from_url(
            self.settings.redis_url, decode_responses=True,
            socket_connect_timeout=5, socket_timeout=10, health_check_interval=30)
        self._submit = self.r.register_script(_LUA_SUBMIT)
        self._cancel = self.r.register_script(_LUA_CANCEL)

    async def ensure_group(self) -> None:
        if self._group_ready:
            return
        try:
            await self.r.xgroup_create(self.stream, GROUP, id="0", mkstream=True)
        except redis.ResponseError as exc:
            if "BUSYGROUP" not in str(exc):
                raise
        self._group_ready = True

    async def ping(self) -> bool:
        try:
            return bool(await self.r.ping())
        except redis.RedisError:
            return False

    async def close(self) -> None:
        await self.r.aclose()

    async def submit(self, request: JobRequest, idempotency_key: str | None = None,
                     client: str = "") -> tuple[str, bool]:
        await self.ensure_group()
        keys, args, job_id, body_hash = self._submit_call(request, idempotency_key, client)
        return self._submit_result(await self._submit(keys=keys, args=args), job_id, body_hash)

    async def get_raw(self, job_id: str) -> dict[str, str]:
        return await self.r.hgetall(self.job_key(job_id))

    async def get(self, job_id: str) -> JobRecord | None:
        raw = await self.get_raw(job_id)
        return record_from_hash(raw) if raw else None

    async def list(self, limit: int = 50, cursor: str | None = None,
                   status: JobStatus | None = None) -> tuple[list[JobRecord], str | None]:
        limit = max(1, min(int(limit), 500))
        out: list[JobRecord] = []
        start = f"({cursor}" if cursor else "+"
        while True:
            batch = await self.r.zrange(self.jobs_index, start, "-", desc=True, bylex=True,
                                        offset=0, num=limit * 2 if status else limit)
            if not batch:
                return out, None
            pipe = self.r.pipeline(transaction=False)
            for jid in batch:
                pipe.hgetall(self.job_key(jid))
            gone, full = _list_page(batch, await pipe.execute(), status, limit, out)
            if gone:
                await self.r.zrem(self.jobs_index, *gone)
            if full:
                return out, full
            start = f"({batch[-1]}"

    async def cancel(self, job_id: str) -> str:
        keys, args = self._cancel_call(job_id)
        return await self._cancel(keys=keys, args=args)

    async def stats(self) -> dict[str, Any]:
        pipe = self.r.pipeline(transaction=False)
        pipe.hgetall(self.stats_key)
        pipe.xlen(self.stream)
        raw, length = await pipe.execute()
        pending = 0
        try:
            pending = int((await self.r.xpending(self.stream, GROUP))["pending"])
        except redis.ResponseError:
            pass
        return self._stats_result(raw, length, pending)
