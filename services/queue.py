"""The job queue on Redis Streams with one consumer group.

Layout (prefix P = settings.key_prefix):
  P:stream            stream of {"job": id} entries, consumer group "workers"
  P:job:<id>          hash: the job record (status, progress, attempts, ...)
  P:job:<id>:req      the validated JobRequest as JSON (deleted when the job finishes)
  P:jobs              sorted set of ids (score 0, ids are time-ordered) for listing
  P:idem:<sha256>     idempotency key -> "<job id> <request sha256>"
  P:stats             counters: submitted, finished:<status>, deferred
  P:batch:<id>        hash: a batch (services.batches); :jobs its job ids, :scene its scene
  P:client:<c>:queued / :running   sets of job ids per caller (quotas, services.quotas)
  P:usage:<c>:<day>   simulated seconds reserved/used by a caller on a UTC day
  P:webhooks          sorted set of due webhook deliveries ("job:<id>" / "batch:<id>")
  P:webhook:<member>  hash: one delivery's state (services.webhooks)

Delivery is at-least-once: a worker reads with XREADGROUP, renews its claim with
XCLAIM ... JUSTID while it works (the heartbeat), and acknowledges in the same Lua
script that stores the outcome. An entry whose worker died goes idle and is taken
over with XAUTOCLAIM. Every state change is one Lua script, so two workers racing on
the same job cannot both complete it: the first completion wins, a late one is told
it lost and drops its files.

The end of a job (one place, `end_job` in Lua) also settles what depends on it, in
the same script: the caller's quota counters (its queued/running sets, and the
simulated seconds reserved at submit replaced by those actually simulated), the
job's webhook (enqueued once per job id, never again), and its batch's counters.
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


class QuotaExceeded(Exception):
    """A submit would take the caller over a limit: `limit` is "max_queued" or
    "sim_seconds_per_day", `current` the value now (jobs queued / seconds used)."""

    def __init__(self, limit: str, current: float, allowed: float, requested: float):
        self.limit, self.current, self.allowed, self.requested = limit, current, allowed, requested
        what = {"max_queued": "queued jobs", "sim_seconds_per_day": "simulated seconds today"}.get(limit, limit)
        super().__init__(f"quota exceeded: {what} {current:g} + {requested:g} requested > limit {allowed:g}")


@dataclass(frozen=True)
class Account:
    """Whom a submit is charged to and the limits it must stay within (0 = none).
    `day` is the UTC day (YYYY-MM-DD) the simulated seconds are counted on."""

    client: str
    max_queued: int = 0
    max_running: int = 0
    sim_seconds_per_day: float = 0.0
    day: str = ""
    day_ttl_s: int = 3 * 24 * 3600


@dataclass(frozen=True)
class NewJob:
    """One job of a submit: its stored request and what it reserves."""

    job_id: str
    request_json: str
    metadata_json: str = ""
    reserve_s: float = 0.0
    batch_index: int | None = None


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

# Shared snippet: end a job. Needs locals job, req, stream, stats, group, now, ttl,
# the key prefix and the simulated seconds the job actually used.
_LUA_END = """
local function enqueue_webhook(prefix, member, url, client, now)
  local wk = prefix .. ':webhook:' .. member
  if redis.call('HSETNX', wk, 'state', 'pending') == 1 then
    redis.call('HSET', wk, 'url', url, 'client', client or '', 'attempts', '0', 'created_at', now)
    redis.call('ZADD', prefix .. ':webhooks', now, member)
  end
end

local function settle(job, prefix, outcome, now, ttl, actual)
  local f = redis.call('HMGET', job, 'id', 'client', 'reserved_s', 'day', 'callback', 'batch')
  local id, client, reserved, day, cb, batch = f[1], f[2], f[3], f[4], f[5], f[6]
  if client then
    redis.call('SREM', prefix .. ':client:' .. client .. ':queued', id)
    redis.call('SREM', prefix .. ':client:' .. client .. ':running', id)
    if reserved and day then
      local uk = prefix .. ':usage:' .. client .. ':' .. day
      if redis.call('EXISTS', uk) == 1 then
        local v = tonumber(redis.call('INCRBYFLOAT', uk, actual - tonumber(reserved)))
        if v < 0 then redis.call('SET', uk, '0', 'KEEPTTL') end
      end
      redis.call('HDEL', job, 'reserved_s')
      redis.call('HSET', job, 'charged_s', tostring(actual))
    end
  end
  if cb then enqueue_webhook(prefix, 'job:' .. id, cb, client, now) end
  if batch then
    local bk = prefix .. ':batch:' .. batch
    if redis.call('EXISTS', bk) == 1 then
      local done = redis.call('HINCRBY', bk, 'done', 1)
      redis.call('HINCRBY', bk, 'n_' .. outcome, 1)
      local total = tonumber(redis.call('HGET', bk, 'total') or '0')
      if done >= total then
        redis.call('HSET', bk, 'finished_at', now)
        redis.call('DEL', bk .. ':scene')
        redis.call('EXPIRE', bk, ttl)
        redis.call('EXPIRE', bk .. ':jobs', ttl)
        local bcb = redis.call('HGET', bk, 'callback')
        if bcb then enqueue_webhook(prefix, 'batch:' .. batch, bcb, redis.call('HGET', bk, 'client'), now) end
      end
    end
  end
end

local function end_job(job, req, stream, stats, group, outcome, now, ttl, prefix, actual)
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
  settle(job, prefix, outcome, now, ttl, actual or 0)
end
"""

# One job or a whole batch, all or nothing, with the caller's quota checked and
# reserved in the same step.
# KEYS: stream, jobs, stats, idem ('' for none)
# ARGV: 1 prefix, 2 now, 3 idem_ttl, 4 idem value ("<id> <request sha256>"), 5 list_max,
#       6 client ('' = no accounting), 7 max_queued (0 = none), 8 max sim seconds a day (0 = none),
#       9 day, 10 day key ttl, 11 simulated seconds to reserve in all,
#       12 fields for every job (JSON object, '' none), 13 batch id ('' none), 14 batch fields (JSON),
#       15 batch scene JSON, then 5 per job: id, request JSON, metadata JSON, reserve_s, batch index
# Returns {1, first id} | {0, existing idem value} | {2, limit name, current value}
_LUA_SUBMIT = """
local prefix, now = ARGV[1], ARGV[2]
if KEYS[4] ~= '' then
  local existing = redis.call('GET', KEYS[4])
  if existing then return {0, existing} end
end
local njobs = (#ARGV - 15) / 5
-- Job ids are new for every call, so a first job that exists already means this
-- call was sent again (the client's retry after a lost reply): it is done.
if redis.call('EXISTS', prefix .. ':job:' .. ARGV[16]) == 1 then return {1, ARGV[16]} end
local client = ARGV[6]
local qk, uk
if client ~= '' then
  qk = prefix .. ':client:' .. client .. ':queued'
  uk = prefix .. ':usage:' .. client .. ':' .. ARGV[9]
  local mq = tonumber(ARGV[7])
  if mq > 0 then
    local q = redis.call('SCARD', qk)
    if q + njobs > mq then return {2, 'max_queued', tostring(q)} end
  end
  local md = tonumber(ARGV[8])
  local reserve = tonumber(ARGV[11])
  if md > 0 then
    local used = tonumber(redis.call('GET', uk) or '0')
    if used + reserve > md then return {2, 'sim_seconds_per_day', tostring(used)} end
  end
  if reserve > 0 then
    redis.call('INCRBYFLOAT', uk, ARGV[11])
  elseif redis.call('EXISTS', uk) == 0 then
    redis.call('SET', uk, '0')
  end
  redis.call('EXPIRE', uk, tonumber(ARGV[10]))
end
local common = nil
if ARGV[12] ~= '' then common = cjson.decode(ARGV[12]) end
local batch = ARGV[13]
local bk = nil
if batch ~= '' then
  bk = prefix .. ':batch:' .. batch
  local bf = cjson.decode(ARGV[14])
  for k, v in pairs(bf) do redis.call('HSET', bk, k, v) end
  redis.call('HSET', bk, 'id', batch, 'created_at', now, 'total', tostring(njobs), 'done', '0')
  redis.call('SET', bk .. ':scene', ARGV[15])
end
local keep = tonumber(ARGV[5])
local first = nil
for i = 0, njobs - 1 do
  local o = 16 + 5 * i
  local id = ARGV[o]
  if not first then first = id end
  local job = prefix .. ':job:' .. id
  redis.call('HSET', job, 'id', id, 'status', 'queued', 'progress', '0',
             'created_at', now, 'attempts', '0', 'metadata', ARGV[o + 2])
  if common then for k, v in pairs(common) do redis.call('HSET', job, k, v) end end
  if client ~= '' then
    redis.call('HSET', job, 'client', client, 'day', ARGV[9], 'reserved_s', ARGV[o + 3])
    redis.call('SADD', qk, id)
  end
  if bk then
    redis.call('HSET', job, 'batch', batch, 'batch_index', ARGV[o + 4])
    redis.call('RPUSH', bk .. ':jobs', id)
  end
  redis.call('SET', job .. ':req', ARGV[o + 1])
  local entry = redis.call('XADD', KEYS[1], '*', 'job', id)
  redis.call('HSET', job, 'entry', entry)
  redis.call('ZADD', KEYS[2], 0, id)
end
local n = redis.call('ZCARD', KEYS[2])
if n > keep then redis.call('ZREMRANGEBYRANK', KEYS[2], 0, n - keep - 1) end
if KEYS[4] ~= '' then
  redis.call('SET', KEYS[4], ARGV[4], 'EX', tonumber(ARGV[3]))
end
redis.call('HINCRBY', KEYS[3], 'submitted', njobs)
return {1, first}
"""

# KEYS: job, req, stream, stats
# ARGV: group, entry, worker, now, max_attempts, ttl, prefix, start nonce
# Returns {action, attempts}; action in run | missing | finished | stale | canceled | exhausted
# | deferred (the caller is at its running-jobs limit: the job went to the back of the queue)
_LUA_START = _LUA_END + """
local job, req, stream, stats = KEYS[1], KEYS[2], KEYS[3], KEYS[4]
local group, entry, worker, now = ARGV[1], ARGV[2], ARGV[3], ARGV[4]
local max_attempts, ttl, prefix, nonce = tonumber(ARGV[5]), tonumber(ARGV[6]), ARGV[7], ARGV[8]
local st = redis.call('HGET', job, 'status')
local function drop()
  redis.call('XACK', stream, group, entry)
  redis.call('XDEL', stream, entry)
end
if not st then drop() return {'missing', 0} end
if st ~= 'queued' and st ~= 'running' then drop() return {'finished', 0} end
local cur = redis.call('HGET', job, 'entry')
if cur and cur ~= entry then drop() return {'stale', 0} end
-- The same call again (the client's retry after a lost reply): the same attempt.
if st == 'running' and nonce ~= '' and redis.call('HGET', job, 'start_nonce') == nonce then
  return {'run', tonumber(redis.call('HGET', job, 'attempts'))}
end
if redis.call('HGET', job, 'cancel') == '1' then
  end_job(job, req, stream, stats, group, 'canceled', now, ttl, prefix, 0)
  return {'canceled', 0}
end
local client = redis.call('HGET', job, 'client')
local rk = nil
if client then rk = prefix .. ':client:' .. client .. ':running' end
if st == 'queued' and rk then
  local mr = tonumber(redis.call('HGET', job, 'max_running') or '0') or 0
  if mr > 0 and redis.call('SCARD', rk) >= mr then
    drop()
    local e = redis.call('XADD', stream, '*', 'job', redis.call('HGET', job, 'id'))
    redis.call('HSET', job, 'entry', e)
    redis.call('HINCRBY', stats, 'deferred', 1)
    return {'deferred', 0}
  end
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
  end_job(job, req, stream, stats, group, 'failed', now, ttl, prefix, 0)
  return {'exhausted', attempts - 1}
end
if rk then
  redis.call('SREM', prefix .. ':client:' .. client .. ':queued', redis.call('HGET', job, 'id'))
  redis.call('SADD', rk, redis.call('HGET', job, 'id'))
end
redis.call('HSET', job, 'status', 'running', 'worker', worker, 'progress', '0', 'start_nonce', nonce)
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
#       formats_json, result_prefix, now, ttl, prefix, simulated seconds
# Returns {won 0/1, final status}
_LUA_FINISH = _LUA_END + """
local job, req, stream, stats = KEYS[1], KEYS[2], KEYS[3], KEYS[4]
local group, entry = ARGV[1], ARGV[2]
local st = redis.call('HGET', job, 'status')
if not st or (st ~= 'queued' and st ~= 'running') then
  redis.call('XACK', stream, group, entry)
  -- The same attempt finishing again (its first reply was lost): it won then.
  if st and ARGV[7] ~= '' and redis.call('HGET', job, 'result_prefix') == ARGV[7] then
    return {1, st}
  end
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
end_job(job, req, stream, stats, group, outcome, ARGV[8], tonumber(ARGV[9]), ARGV[10],
        tonumber(ARGV[11]) or 0)
return {1, outcome}
"""

# KEYS: job, stream
# ARGV: group, entry, worker, last_error, count_attempt ('1'/'0'), prefix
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
local client = redis.call('HGET', KEYS[1], 'client')
if client then
  local id = redis.call('HGET', KEYS[1], 'id')
  redis.call('SREM', ARGV[6] .. ':client:' .. client .. ':running', id)
  redis.call('SADD', ARGV[6] .. ':client:' .. client .. ':queued', id)
end
if ARGV[4] ~= '' then redis.call('HSET', KEYS[1], 'last_error', ARGV[4]) end
if ARGV[5] ~= '1' then redis.call('HINCRBY', KEYS[1], 'attempts', -1) end
return 'queued'
"""

# KEYS: job, req, stream, stats
# ARGV: group, now, ttl, prefix
# Returns 'missing' | 'canceled' | 'canceling' | <finished status>
_LUA_CANCEL = _LUA_END + """
local st = redis.call('HGET', KEYS[1], 'status')
if not st then return 'missing' end
if st == 'queued' then
  end_job(KEYS[1], KEYS[2], KEYS[3], KEYS[4], ARGV[1], 'canceled', ARGV[2], tonumber(ARGV[3]), ARGV[4], 0)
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

    def batch_key(self, batch_id: str) -> str:
        return f"{self._p}:batch:{batch_id}"

    def client_key(self, client: str, which: str) -> str:
        return f"{self._p}:client:{client}:{which}"

    def usage_key(self, client: str, day: str) -> str:
        return f"{self._p}:usage:{client}:{day}"

    def submit_call(self, jobs: list[NewJob], *, idem: str = "", body_hash: str = "",
                    account: Account | None = None, fields: dict | None = None,
                    batch_id: str = "", batch_fields: dict | None = None, batch_scene: str = ""):
        """Keys and arguments of the submit script for one job or a batch.
        `fields` are set on every job hash; `idem` is a full idempotency key name."""
        first = batch_id or jobs[0].job_id
        a = account
        reserve = sum(j.reserve_s for j in jobs) if a else 0.0
        keys = [self.stream, self.jobs_index, self.stats_key, idem]
        args: list = [self._p, repr(time.time()), self.settings.idempotency_ttl_s, f"{first} {body_hash}",
                      self.settings.list_max_jobs,
                      a.client if a else "", int(a.max_queued) if a else 0,
                      repr(float(a.sim_seconds_per_day)) if a else "0", a.day if a else "",
                      int(a.day_ttl_s) if a else 0, repr(float(reserve)),
                      json.dumps({k: str(v) for k, v in fields.items()}) if fields else "",
                      batch_id, json.dumps({k: str(v) for k, v in (batch_fields or {}).items()}), batch_scene]
        for j in jobs:
            args += [j.job_id, j.request_json, j.metadata_json, repr(float(j.reserve_s)),
                     "" if j.batch_index is None else str(j.batch_index)]
        return keys, args, reserve

    @staticmethod
    def submit_result(res, first_id: str, body_hash: str, account: Account | None = None,
                      requested: float = 0.0) -> tuple[str, bool]:
        code = int(res[0])
        if code == 1:
            return first_id, True
        if code == 2:
            limit, current = res[1], float(res[2])
            allowed = (account.max_queued if limit == "max_queued" else account.sim_seconds_per_day) if account else 0
            raise QuotaExceeded(limit, current, float(allowed), requested)
        existing_id, _, existing_hash = res[1].partition(" ")
        if existing_hash != body_hash:
            raise IdempotencyConflict(existing_id)
        return existing_id, False

    def _submit_call(self, request: JobRequest, idempotency_key: str | None, client: str,
                     account: Account | None = None, reserve_s: float = 0.0):
        body = request.model_dump_json()
        body_hash = hashlib.sha256(body.encode()).hexdigest()
        job_id = new_job_id()
        idem = self.idem_key(idempotency_key, client) if idempotency_key else ""
        fields: dict = {}
        if request.callback_url:
            fields["callback"] = request.callback_url
        if account is not None and account.max_running:
            fields["max_running"] = int(account.max_running)
        job = NewJob(job_id, body, json.dumps(request.metadata) if request.metadata is not None else "",
                     reserve_s if account else 0.0)
        keys, args, reserve = self.submit_call([job], idem=idem, body_hash=body_hash, account=account,
                                               fields=fields)
        return keys, args, job_id, body_hash, reserve

    def _cancel_call(self, job_id: str):
        return ([self.job_key(job_id), self.req_key(job_id), self.stream, self.stats_key],
                [GROUP, repr(time.time()), self.settings.finished_ttl_s, self._p])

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
               client: str = "", *, account: Account | None = None, reserve_s: float = 0.0) -> tuple[str, bool]:
        """Queue a validated request. Returns (job id, created). With an
        idempotency key already used for the same request, returns that job with
        created False; for a different request raises IdempotencyConflict. With an
        `account`, the job counts against its limits (QuotaExceeded when over) and
        reserves `reserve_s` simulated seconds."""
        self.ensure_group()
        keys, args, job_id, body_hash, reserve = self._submit_call(request, idempotency_key, client,
                                                                   account, reserve_s)
        return self.submit_result(self._submit(keys=keys, args=args), job_id, body_hash, account, reserve)

    def run_submit(self, keys, args):
        self.ensure_group()
        return self._submit(keys=keys, args=args)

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
        acknowledged for every other action). A call the client re-sends after a
        lost reply (same nonce) is the same attempt, not a reclaim."""
        action, attempts = self._start(
            keys=[self.job_key(d.job_id), self.req_key(d.job_id), self.stream, self.stats_key],
            args=[GROUP, d.entry_id, consumer, repr(time.time()), self.settings.max_attempts,
                  self.settings.finished_ttl_s, self._p, secrets.token_hex(8)])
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
        A 'succeeded' outcome becomes 'canceled' when a cancel was requested.
        Repeating the call with the same result_prefix returns what the first one
        did (won True), so a retry after a lost reply cannot disown its files."""
        if outcome not in FINISHED:
            raise ValueError(f"bad outcome {outcome!r}")
        simulated = 0.0
        if outcome != "canceled" and isinstance(metrics, dict):
            try:
                simulated = max(0.0, float(metrics.get("duration_s") or 0.0))
            except (TypeError, ValueError):
                simulated = 0.0
        won, final = self._finish(
            keys=[self.job_key(d.job_id), self.req_key(d.job_id), self.stream, self.stats_key],
            args=[GROUP, d.entry_id, outcome, error or "",
                  json.dumps(metrics, default=str) if metrics is not None else "",
                  json.dumps(sorted(formats or [])), result_prefix, repr(time.time()),
                  self.settings.finished_ttl_s, self._p, repr(simulated)])
        return bool(int(won)), final

    def requeue(self, d: Delivery, consumer: str, last_error: str = "",
                count_attempt: bool = True) -> str:
        """Put a running job of this consumer back in the queue (retry, or shutdown
        with count_attempt False). Returns the job's status afterwards."""
        return self._requeue(keys=[self.job_key(d.job_id), self.stream],
                             args=[GROUP, d.entry_id, consumer, last_error[:2000],
                                   "1" if count_attempt else "0", self._p])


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
        batch_id=raw.get("batch") or None,
        batch_index=int(raw["batch_index"]) if raw.get("batch_index") else None,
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
                     client: str = "", *, account: Account | None = None,
                     reserve_s: float = 0.0) -> tuple[str, bool]:
        await self.ensure_group()
        keys, args, job_id, body_hash, reserve = self._submit_call(request, idempotency_key, client,
                                                                   account, reserve_s)
        return self.submit_result(await self._submit(keys=keys, args=args), job_id, body_hash, account, reserve)

    async def run_submit(self, keys, args):
        await self.ensure_group()
        return await self._submit(keys=keys, args=args)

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
