"""The API's work, as plain (async) functions over an AsyncJobQueue and a Storage
(no FastAPI here, so they are easy to call from tests, scripts or another front
end). Validation is CPU work: bodies over OFFLOAD_BYTES are parsed in a thread so a
big embedded mesh does not stall the event loop, and the geometry checks of mesh
objects (`check_meshes`: parse, units, floor, the seat of a mesh that is sat on)
always run in a thread."""
from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from services.errors import InputError
from starlette.concurrency import run_in_threadpool

from services import quotas
from services.queue import AsyncJobQueue, QuotaExceeded
from services.schemas import (
    FieldError,
    JobRecord,
    JobStatus,
    SceneValidationError,
    parse_job_request,
    parse_scene,
)
from services.storage import Storage, result_name

JOB_ID_RE = re.compile(r"^[0-9a-f]{24}$")
IDEMPOTENCY_KEY_RE = re.compile(r"^[\x21-\x7e]{1,255}$")

OFFLOAD_BYTES = 256 * 1024

CONTENT_TYPES = {"npz": "application/octet-stream", "json": "application/json"}


class NotFound(Exception):
    pass


class Conflict(Exception):
    pass


def decode_json_body(body: bytes) -> Any:
    if not body:
        raise SceneValidationError([FieldError(loc=["body"], msg="request body is empty; expected JSON")])
    try:
        return json.loads(body)
    except RecursionError:
        raise SceneValidationError([FieldError(loc=["body"], msg="JSON nested too deeply", type="json_invalid")]) from None
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise SceneValidationError([FieldError(loc=["body"], msg=f"invalid JSON: {exc}", type="json_invalid")]) from None


def parse_job_body(body: bytes):
    return parse_job_request(decode_json_body(body))


async def _cpu(fn, *args):
    if sum(len(a) for a in args if isinstance(a, (bytes, bytearray))) > OFFLOAD_BYTES:
        return await run_in_threadpool(fn, *args)
    return fn(*args)


async def submit_job(queue: AsyncJobQueue, body: bytes, idempotency_key: str | None = None,
                     client: str = "") -> tuple[str, JobStatus, bool]:
    """Validate and queue. Returns (id, status, created)."""
    if idempotency_key is not None and not IDEMPOTENCY_KEY_RE.match(idempotency_key):
        raise SceneValidationError([FieldError(
            loc=["header", "Idempotency-Key"], msg="must be 1-255 printable ASCII characters without spaces")])
    req = await _cpu(parse_job_body, body)
    await check_meshes(req.scene, [req.instruction])
    await check_seat_numbers(req.scene, [(["instruction"], req.instruction)])
    if req.callback_url:
        await check_callback(req.callback_url, queue.settings, ["callback_url"])
    account = quotas.account_for(client, queue.settings)
    reserve = quotas.estimate_sim_seconds(req.scene, req.instruction, req.options, queue.settings)
    try:
        job_id, created = await queue.submit(req, idempotency_key, client, account=account, reserve_s=reserve)
    except QuotaExceeded as exc:
        await explain_quota(queue, exc, client)
        raise
    if created:
        return job_id, JobStatus.queued, True
    rec = await queue.get(job_id)
    return job_id, (rec.status if rec else JobStatus.queued), False


async def check_meshes(scene, instructions, *, all_seats: bool = False) -> list[dict]:
    """The geometry checks of the scene's mesh objects (simulation.meshes.inspect_scene_meshes:
    every mesh parsed, the seat of every mesh a sit action uses found and checked), in
    a worker thread: a seat search casts rays over the whole mesh (see "Furniture
    meshes" in the README for the time). Returns one report per mesh object; raises
    SceneValidationError with every problem, at the object's field."""
    if not any(o.kind == "mesh" for o in scene.objects):
        return []
    from simulation.meshes import inspect_scene_meshes

    reports, problems = await run_in_threadpool(inspect_scene_meshes, scene, instructions, all_seats=all_seats)
    if problems:
        raise SceneValidationError([FieldError(loc=list(p.loc), msg=p.msg, type="mesh") for p in problems])
    return reports


async def check_seat_numbers(scene, instructions) -> None:
    """Every sit action's `seat` is one its object has (planner.scene.seat_number_problems;
    `instructions` as (loc, instruction) pairs), else a SceneValidationError at the
    field. Meshes' seats come from the search check_meshes memoised."""
    from planner.scene import seat_number_problems

    if not any(a.do == "sit" and a.seat is not None for _, ins in instructions for a in ins.actions):
        return
    if any(o.kind == "mesh" for o in scene.objects):
        problems = await run_in_threadpool(seat_number_problems, scene, instructions)
    else:
        problems = seat_number_problems(scene, instructions)
    if problems:
        raise SceneValidationError([FieldError(loc=list(p.loc), msg=p.msg, type="seat") for p in problems])


async def check_callback(url: str, settings, loc: list) -> None:
    """The server's callback policy (allow-list, private addresses) as a 422 at `loc`."""
    from services.webhooks import check_callback_url

    if settings.callback_allow_private:
        why = check_callback_url(url, settings)  # no DNS needed
    else:
        why = await run_in_threadpool(check_callback_url, url, settings)
    if why:
        raise SceneValidationError([FieldError(loc=loc, msg=why, type="callback_url")])


async def explain_quota(queue: AsyncJobQueue, exc: QuotaExceeded, client: str) -> None:
    """Attach retry_after (seconds) to a QuotaExceeded before it becomes a 429."""
    active = 0
    try:
        u = await quotas.ausage(queue, client)
        active = u.queued + u.running
    except Exception:
        pass
    exc.retry_after = quotas.retry_after(exc, active, queue.settings)


async def get_job(queue: AsyncJobQueue, job_id: str) -> JobRecord:
    if not JOB_ID_RE.match(job_id):
        raise NotFound(f"job {job_id!r} not found")
    rec = await queue.get(job_id)
    if rec is None:
        raise NotFound(f"job {job_id!r} not found (unknown or expired)")
    return rec


async def list_jobs(queue: AsyncJobQueue, limit: int, cursor: str | None, status: JobStatus | None):
    if cursor is not None and not JOB_ID_RE.match(cursor):
        raise SceneValidationError([FieldError(loc=["query", "cursor"], msg="invalid cursor")])
    return await queue.list(limit=limit, cursor=cursor, status=status)


async def cancel_job(queue: AsyncJobQueue, job_id: str) -> tuple[JobRecord, bool]:
    """Returns (record, immediate). immediate False: the job is running and the
    worker will stop it. Raises Conflict for a job that already finished."""
    if not JOB_ID_RE.match(job_id):
        raise NotFound(f"job {job_id!r} not found")
    result = await queue.cancel(job_id)
    if result == "missing":
        raise NotFound(f"job {job_id!r} not found (unknown or expired)")
    rec = await queue.get(job_id)
    if rec is None:
        raise NotFound(f"job {job_id!r} not found (unknown or expired)")
    if result in ("succeeded", "failed"):
        raise Conflict(f"job {job_id} already {result}; nothing to cancel")
    return rec, result == "canceled"


@dataclass
class Clip:
    path: Path | None
    url: str | None
    data: bytes | None
    media_type: str
    filename: str
    partial: bool


async def get_clip(queue: AsyncJobQueue, storage: Storage, job_id: str, fmt: str) -> Clip:
    """The stored clip, or NotFound/Conflict with a message saying why not."""
    if not JOB_ID_RE.match(job_id):
        raise NotFound(f"job {job_id!r} not found")
    raw = await queue.get_raw(job_id)
    if not raw:
        raise NotFound(f"job {job_id!r} not found (unknown or expired)")
    status = raw.get("status")
    formats = json.loads(raw.get("formats") or "[]")
    prefix = raw.get("result_prefix") or ""
    if status in ("queued", "running"):
        raise NotFound(f"the clip is not available yet: job is {status}")
    if status == "canceled":
        raise Conflict("job was canceled; it has no clip")
    if not formats or not prefix:
        reason = raw.get("error") or "no result"
        raise Conflict(f"job {status} without a clip: {reason}")
    if fmt not in formats:
        raise NotFound(f"format {fmt!r} was not produced for this job; available: {', '.join(formats)}")
    name = result_name(prefix, fmt)
    path = storage.path(job_id, name)
    url = None if path else storage.url(job_id, name)
    data = None
    if path is None and url is None:
        try:
            data = storage.get(job_id, name)
        except FileNotFoundError:
            raise NotFound("the clip file is missing from storage (expired or deleted)") from None
    return Clip(path=path, url=url, data=data, media_type=CONTENT_TYPES.get(fmt, "application/octet-stream"),
                filename=f"{job_id}.{fmt}", partial=status == "failed")


async def validate_scene_body(body: bytes) -> dict:
    """POST /v1/scenes/validate: {"scene": {...}, "instruction": {...}?} or a bare
    scene. Raises SceneValidationError; returns a small summary when valid, with
    what was detected on each mesh object (its seat, its hull count where known) and
    the seats of every object one can sit on (a sit action's `seat` numbers)."""
    from planner.scene import seats_report

    scene, instr = await _cpu(_parse_scene_body, body)
    meshes = await check_meshes(scene, [instr] if instr is not None else [], all_seats=True)
    if instr is not None:
        await check_seat_numbers(scene, [(["instruction"], instr)])
    seats = await run_in_threadpool(seats_report, scene) if meshes else seats_report(scene)
    return {"ok": True, "objects": len(scene.objects), "actions": len(instr.actions) if instr else 0,
            "meshes": meshes, "seats": seats}


def _parse_scene_body(body: bytes):
    data = decode_json_body(body)
    if isinstance(data, dict) and "scene" in data:
        extra = set(data) - {"scene", "instruction"}
        if extra:
            raise SceneValidationError([FieldError(loc=[sorted(extra)[0]], msg="unknown field (not allowed here)",
                                                   type="extra_forbidden")])
        return parse_scene(data["scene"], data.get("instruction"))
    return parse_scene(data)


def input_error_detail(exc: InputError) -> list[dict]:
    return [exc.as_dict()]
