"""Batches: one scene, many instructions and/or seeds, fanned out into ordinary jobs
on the same queue.

Layout (prefix P, next to services.queue's keys):
  P:batch:<id>          hash: id, created_at, total, done, n_<status>, client, callback,
                        metadata, instructions, seeds, cancel, finished_at
  P:batch:<id>:jobs     list of the job ids in batch_index order
  P:batch:<id>:scene    the validated scene as JSON, stored once for all jobs
                        (deleted when the last job finishes)

A batch job's stored request is small: `{"scene_ref": <batch id>, "instruction",
"options", "callback_url"}`. Workers resolve the reference with `load_job_request`,
which keeps the parsed scene per batch in the process, so the scene JSON (with any
embedded meshes) is read and validated once per worker, not once per job; the
MuJoCo model and the planner are then cached by the scene's content hash
(simulation.scene_model, worker.pipeline), and the meshes' convex decompositions on disk
(simulation.meshes, shared by the workers of a host through INTERSCENE_CACHE_DIR).

Everything about a batch's creation is one Lua script (services.queue._LUA_SUBMIT):
the jobs, the batch record and the quota reservation happen together or not at all.
Counts per finished status are kept by the end-of-job script; queued/running are
read from the jobs themselves.
"""
from __future__ import annotations

import hashlib
import json
import threading
import time
from collections import OrderedDict
from typing import Any

from services.queue import _LUA_END, GROUP, Account, NewJob, new_job_id
from services.schemas import (
    BatchRecord,
    BatchRequest,
    BatchStatus,
    JobRequest,
    Scene,
)

SCENE_REF = '{"scene_ref":'

# KEYS: batch, stream, stats
# ARGV: group, now, ttl, prefix
# Returns {canceled now, canceling (running: their workers stop them)} or {-1, 0} unknown batch
_LUA_CANCEL_BATCH = _LUA_END + """
if redis.call('EXISTS', KEYS[1]) == 0 then return {-1, 0} end
local prefix, ttl = ARGV[4], tonumber(ARGV[3])
redis.call('HSET', KEYS[1], 'cancel', '1')
local ids = redis.call('LRANGE', KEYS[1] .. ':jobs', 0, -1)
local canceled, canceling = 0, 0
for _, id in ipairs(ids) do
  local job = prefix .. ':job:' .. id
  local st = redis.call('HGET', job, 'status')
  if st == 'queued' then
    end_job(job, job .. ':req', KEYS[2], KEYS[3], ARGV[1], 'canceled', ARGV[2], ttl, prefix, 0)
    canceled = canceled + 1
  elseif st == 'running' then
    redis.call('HSET', job, 'cancel', '1')
    canceling = canceling + 1
  end
end
return {canceled, canceling}
"""


def batch_body_hash(req: BatchRequest) -> str:
    return hashlib.sha256(("batch\n" + req.model_dump_json()).encode()).hexdigest()


def job_request_json(batch_id: str, instruction_json: str, options_json: str, callback_url: str | None) -> str:
    """The stored request of one batch job (starts with SCENE_REF: workers look for it)."""
    cb = json.dumps(callback_url) if callback_url else "null"
    return (f'{{"scene_ref":{json.dumps(batch_id)},"instruction":{instruction_json},'
            f'"options":{options_json},"callback_url":{cb}}}')


def build_jobs(req: BatchRequest, batch_id: str, reserve_fn=None) -> list[NewJob]:
    """One NewJob per (instruction, seed), in batch_index order."""
    seeds = req.seed_list()
    jobs = []
    for i, ins in enumerate(req.instruction_list()):
        ins_json = ins.model_dump_json()
        for k, seed in enumerate(seeds):
            opts = req.options.model_copy(update={"seed": seed})
            reserve = float(reserve_fn(req.scene, ins, opts)) if reserve_fn else 0.0
            jobs.append(NewJob(new_job_id(), job_request_json(batch_id, ins_json, opts.model_dump_json(),
                                                              req.callback_url),
                               "", reserve, i * len(seeds) + k))
    return jobs


def submit_args(queue, req: BatchRequest, idempotency_key: str | None, client: str,
                account: Account | None, reserve_fn=None):
    """(keys, args, batch id, body hash, reserved seconds) for queue.run_submit."""
    batch_id = new_job_id()
    body_hash = batch_body_hash(req)
    idem = queue.idem_key("batch\0" + idempotency_key, client) if idempotency_key else ""
    jobs = build_jobs(req, batch_id, reserve_fn if account is not None else None)
    meta = json.dumps(req.metadata) if req.metadata is not None else ""
    fields: dict[str, Any] = {}
    if req.callback_url:
        fields["callback"] = req.callback_url
    if meta:
        fields["metadata"] = meta
    if account is not None and account.max_running:
        fields["max_running"] = int(account.max_running)
    bfields: dict[str, Any] = {"instructions": len(req.instruction_list()), "seeds": json.dumps(req.seed_list())}
    if meta:
        bfields["metadata"] = meta
    if req.callback_url:
        bfields["callback"] = req.callback_url
    if account is not None:
        bfields["client"] = account.client
    keys, args, reserve = queue.submit_call(jobs, idem=idem, body_hash=body_hash, account=account, fields=fields,
                                            batch_id=batch_id, batch_fields=bfields,
                                            batch_scene=req.scene.model_dump_json())
    return keys, args, batch_id, body_hash, reserve


async def asubmit_batch(aqueue, req: BatchRequest, idempotency_key: str | None = None, client: str = "",
                        account: Account | None = None, reserve_fn=None) -> tuple[str, bool]:
    """Queue every job of a validated batch. Returns (batch id, created); raises
    QuotaExceeded / IdempotencyConflict like a single submit."""
    keys, args, batch_id, body_hash, reserve = submit_args(aqueue, req, idempotency_key, client, account,
                                                           reserve_fn)
    res = await aqueue.run_submit(keys, args)
    return aqueue.submit_result(res, batch_id, body_hash, account, reserve)


def submit_batch(queue, req: BatchRequest, idempotency_key: str | None = None, client: str = "",
                 account: Account | None = None, reserve_fn=None) -> tuple[str, bool]:
    keys, args, batch_id, body_hash, reserve = submit_args(queue, req, idempotency_key, client, account,
                                                           reserve_fn)
    res = queue.run_submit(keys, args)
    return queue.submit_result(res, batch_id, body_hash, account, reserve)


def _record(raw: dict, ids: list[str], statuses: list[str | None]) -> BatchRecord:
    # Finished counts come from the batch's own counters (kept by the end-of-job
    # script, so they survive the jobs' records expiring); the others from the jobs.
    counts = {"queued": 0, "running": 0}
    for st in statuses:
        if st in counts:
            counts[st] += 1
    for st in ("succeeded", "failed", "canceled"):
        counts[st] = int(raw.get(f"n_{st}") or 0)
    total = int(raw.get("total") or len(ids))
    done = int(raw.get("done") or 0)
    finished = bool(raw.get("finished_at")) or done >= total
    return BatchRecord(
        id=raw["id"], status=BatchStatus.finished if finished else BatchStatus.running,
        created_at=float(raw.get("created_at") or 0.0),
        finished_at=float(raw["finished_at"]) if raw.get("finished_at") else None,
        total=total, counts=counts, job_ids=ids, instructions=int(raw.get("instructions") or 0),
        seeds=json.loads(raw.get("seeds") or "[]"),
        metadata=json.loads(raw["metadata"]) if raw.get("metadata") else None,
        cancel_requested=raw.get("cancel") == "1")


def get_batch(queue, batch_id: str) -> BatchRecord | None:
    bk = queue.batch_key(batch_id)
    ids = queue.r.lrange(bk + ":jobs", 0, -1)  # fixed at submit
    # The batch's counters and its jobs' statuses in one transaction: read apart, a
    # job that finishes in between is in neither (counts one short of the total).
    pipe = queue.r.pipeline(transaction=True)
    pipe.hgetall(bk)
    for jid in ids:
        pipe.hget(queue.job_key(jid), "status")
    raw, *statuses = pipe.execute()
    if not raw:
        return None
    return _record(raw, ids, statuses)


async def aget_batch(aqueue, batch_id: str) -> BatchRecord | None:
    bk = aqueue.batch_key(batch_id)
    ids = await aqueue.r.lrange(bk + ":jobs", 0, -1)
    pipe = aqueue.r.pipeline(transaction=True)  # one snapshot, as in get_batch
    pipe.hgetall(bk)
    for jid in ids:
        pipe.hget(aqueue.job_key(jid), "status")
    raw, *statuses = await pipe.execute()
    if not raw:
        return None
    return _record(raw, ids, statuses)


def _cancel_args(queue, batch_id: str):
    return ([queue.batch_key(batch_id), queue.stream, queue.stats_key],
            [GROUP, repr(time.time()), queue.settings.finished_ttl_s, queue.settings.key_prefix])


def cancel_batch(queue, batch_id: str) -> tuple[int, int] | None:
    """Cancel every unfinished job: (canceled now, running ones asked to stop), or
    None for an unknown batch."""
    script = queue.r.register_script(_LUA_CANCEL_BATCH)
    keys, args = _cancel_args(queue, batch_id)
    a, b = script(keys=keys, args=args)
    return None if int(a) < 0 else (int(a), int(b))


async def acancel_batch(aqueue, batch_id: str) -> tuple[int, int] | None:
    script = aqueue.r.register_script(_LUA_CANCEL_BATCH)
    keys, args = _cancel_args(aqueue, batch_id)
    a, b = await script(keys=keys, args=args)
    return None if int(a) < 0 else (int(a), int(b))


# ---------------------------------------------------------------------------
# Worker side
# ---------------------------------------------------------------------------

SCENE_CACHE_SIZE = 8
_SCENES: "OrderedDict[str, Scene]" = OrderedDict()
_SCENES_LOCK = threading.Lock()
_SCENE_STATS = {"hits": 0, "misses": 0}


def _batch_scene(queue, batch_id: str) -> Scene | None:
    with _SCENES_LOCK:
        sc = _SCENES.get(batch_id)
        if sc is not None:
            _SCENES.move_to_end(batch_id)
            _SCENE_STATS["hits"] += 1
            return sc
    raw = queue.r.get(queue.batch_key(batch_id) + ":scene")
    if raw is None:
        return None
    sc = Scene.model_validate_json(raw)
    with _SCENES_LOCK:
        _SCENE_STATS["misses"] += 1
        _SCENES[batch_id] = sc
        while len(_SCENES) > SCENE_CACHE_SIZE:
            _SCENES.popitem(last=False)
    return sc


def scene_cache_info() -> dict:
    with _SCENES_LOCK:
        return {"size": len(_SCENES), **_SCENE_STATS}


def load_job_request(queue, job_id: str) -> JobRequest | None:
    """The job's validated request (a batch job's scene resolved from its batch), or
    None when the stored data is gone. Raises pydantic.ValidationError for bad data."""
    raw = queue.load_request(job_id)
    if raw is None:
        return None
    if not raw.startswith(SCENE_REF):
        return JobRequest.model_validate_json(raw)
    d = json.loads(raw)
    scene = _batch_scene(queue, d["scene_ref"])
    if scene is None:
        return None
    return JobRequest.model_validate({"scene": scene, "instruction": d["instruction"], "options": d["options"],
                                      "callback_url": d.get("callback_url")})


__all__ = ["asubmit_batch", "submit_batch", "get_batch", "aget_batch", "cancel_batch", "acancel_batch",
           "load_job_request", "build_jobs", "scene_cache_info", "SCENE_REF"]
