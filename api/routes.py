"""HTTP routes. Thin: parse the HTTP bits, call api.service, shape the response."""
from __future__ import annotations

import json
from functools import lru_cache

from fastapi import APIRouter, Depends, HTTPException, Query, Request, Response
from starlette.concurrency import run_in_threadpool
from fastapi.responses import FileResponse, JSONResponse, PlainTextResponse, RedirectResponse
from prometheus_client import CONTENT_TYPE_LATEST, generate_latest
from typing import Literal

from api import service
from api.conversion import ClipConverter, ConversionError
from api.auth import require_api_key
from services.queue import AsyncJobQueue
from services.storage import result_name
from services.storage import scene_name as stored_scene_name
from services.schemas import (
    JobList,
    JobRecord,
    JobRequest,
    JobStatus,
    JobSubmitted,
    Scene,
    instruction_json_schema,
    job_request_json_schema,
    scene_json_schema,
)

REF = "#/components/schemas/{model}"


def _body_doc(model, description: str) -> dict:
    return {"requestBody": {"required": True, "description": description, "content": {
        "application/json": {"schema": {"$ref": REF.format(model=model.__name__)}}}}}


async def raw_body(request: Request) -> bytes:
    return await request.body()


api = APIRouter(prefix="/v1", dependencies=[Depends(require_api_key)])
ops = APIRouter()

ERRORS = {
    401: {"description": "missing or invalid API key"},
    422: {"description": 'invalid input: {"detail": [{"loc": [...], "msg": "..."}]}'},
}


_SUBMIT_DOC = _body_doc(JobRequest, "scene + instruction + options")
_SUBMIT_DOC["parameters"] = [{
    "name": "Idempotency-Key", "in": "header", "required": False, "schema": {"type": "string", "maxLength": 255},
    "description": "repeat a submit safely: the same key (per API key) returns the same job for 24 h"}]


@api.post("/jobs", status_code=202, tags=["jobs"],
          responses={**ERRORS, 202: {"model": JobSubmitted, "description": "queued"},
                     409: {"description": "Idempotency-Key reused with a different body"},
                     413: {"description": "body too large"}},
          openapi_extra=_SUBMIT_DOC)
async def submit_job(request: Request):
    """Queue a motion-synthesis job. Poll `GET /v1/jobs/{id}` for its status."""
    # The hot path: body and header read directly (no per-request dependency
    # solving), the response built by hand.
    body = await request.body()
    job_id, status, created = await service.submit_job(
        request.app.state.aqueue, body, request.headers.get("idempotency-key"),
        getattr(request.state, "client", ""))
    headers = {"Location": f"/v1/jobs/{job_id}"}
    if not created:
        headers["Idempotent-Replayed"] = "true"
    return Response(b'{"id":"%s","status":"%s"}' % (job_id.encode(), status.value.encode()), status_code=202,
                    media_type="application/json", headers=headers)


@api.get("/jobs", response_model=JobList, tags=["jobs"], responses=ERRORS)
async def list_jobs(request: Request, limit: int = Query(50, ge=1, le=500),
              cursor: str | None = Query(None, description="next_cursor of the previous page"),
              status: JobStatus | None = Query(None)):
    """Jobs, newest first, paged with `cursor`."""
    jobs, nxt = await service.list_jobs(request.app.state.aqueue, limit, cursor, status)
    return JobList(jobs=jobs, next_cursor=nxt)


@api.get("/jobs/{job_id}", response_model=JobRecord, tags=["jobs"],
         responses={**ERRORS, 404: {"description": "unknown or expired job"}})
async def get_job(job_id: str, request: Request):
    return await service.get_job(request.app.state.aqueue, job_id)


@api.delete("/jobs/{job_id}", response_model=JobRecord, tags=["jobs"],
            responses={**ERRORS, 202: {"description": "running: the worker will stop it"},
                       404: {"description": "unknown job"}, 409: {"description": "already finished"}})
async def cancel_job(job_id: str, request: Request, response: Response):
    """Cancel: a queued job is canceled at once (200); a running one is stopped by
    its worker shortly (202, then status `canceled`)."""
    rec, immediate = await service.cancel_job(request.app.state.aqueue, job_id)
    if not immediate and rec.status == JobStatus.running:
        response.status_code = 202
    return rec


_EXPORTS = ("bvh", "glb", "mp4")
async def _exported_clip(queue, storage, converter: ClipConverter, job_id: str, fmt: str) -> tuple[service.Clip, bool]:
    """bvh / glb / mp4 made from the job's stored clip on the first request, then kept
    in storage beside it. The scene's objects go into GLB/MP4 when the job's folder
    has `<result prefix>/scene.json` (the queued request, with its scene, is deleted
    from Redis when the job finishes); without it the file is stored as
    `clip.noscene.<fmt>` and holds the character and a floor only. Returns the clip
    and whether the scene is in it."""
    raw = await queue.get_raw(job_id) if service.JOB_ID_RE.match(job_id) else {}
    stored = json.loads((raw or {}).get("formats") or "[]")
    src_fmt = "npz" if "npz" in stored or "json" not in stored else "json"
    src = await service.get_clip(queue, storage, job_id, src_fmt)  # status checks: 404 / 409
    prefix = raw["result_prefix"]
    scene_name = stored_scene_name(prefix)
    if not await run_in_threadpool(storage.exists, job_id, scene_name):
        scene_name = None
    name = result_name(prefix, fmt if scene_name else f"noscene.{fmt}")
    if not await run_in_threadpool(storage.exists, job_id, name):
        try:
            await converter.convert(storage, job_id, prefix, src_fmt, fmt, name, scene_name)
        except ConversionError as exc:
            if exc.status == 404:
                raise service.NotFound(str(exc)) from None
            raise HTTPException(exc.status, str(exc)) from None
    from services.exports import MEDIA_TYPES

    path = storage.path(job_id, name)
    url = None if path else storage.url(job_id, name)
    data = None if (path or url) else await run_in_threadpool(storage.get, job_id, name)
    return service.Clip(path=path, url=url, data=data, media_type=MEDIA_TYPES[fmt], filename=f"{job_id}.{fmt}",
                        partial=src.partial), scene_name is not None


@api.get("/jobs/{job_id}/clip", tags=["jobs"],
         responses={**ERRORS, 200: {"content": {"application/octet-stream": {}, "application/json": {},
                                                "model/gltf-binary": {}, "video/mp4": {}}},
                    404: {"description": "not available (yet)"}, 409: {"description": "canceled or failed"}})
async def get_clip(job_id: str, request: Request,
                   format: Literal["npz", "json", "bvh", "glb", "mp4"] = Query("npz")):
    """The motion clip. A failed job that kept a partial clip serves it with header
    `X-Clip-Partial: true`. bvh, glb and mp4 (640x360, 30 fps) are converted from the
    stored clip on the first request (an MP4 takes a few seconds per clip second)
    and kept in storage; `X-Export-Scene: included | absent` says whether the scene's
    objects are in it."""
    queue, storage = request.app.state.aqueue, request.app.state.storage
    headers = {}
    if format in _EXPORTS:
        clip, with_scene = await _exported_clip(queue, storage, request.app.state.converter, job_id, format)
        headers["X-Export-Scene"] = "included" if with_scene else "absent"
    else:
        clip = await service.get_clip(queue, storage, job_id, format)
    if clip.partial:
        headers["X-Clip-Partial"] = "true"
    if clip.path is not None:
        return FileResponse(clip.path, media_type=clip.media_type, filename=clip.filename, headers=headers)
    if clip.url is not None:
        return RedirectResponse(clip.url, status_code=307, headers=headers)
    headers["Content-Disposition"] = f'attachment; filename="{clip.filename}"'
    return Response(clip.data, media_type=clip.media_type, headers=headers)


@api.post("/scenes/validate", tags=["scenes"], responses=ERRORS,
          openapi_extra={"requestBody": {"required": True, "description":
                         '{"scene": Scene, "instruction": Instruction (optional)} or a bare Scene',
                         "content": {"application/json": {"schema": {"type": "object"}}}}})
async def validate_scene(body: bytes = Depends(raw_body)):
    """Check a scene (and optionally an instruction) without queueing anything, mesh
    objects included (parsed; the seat of a mesh that is sat on searched and checked).
    Answers `{"ok": true, "objects", "actions", "meshes": [...]}`: per mesh object its
    seat (world position, height above the floor, facing, width, depth) or why it has
    none, and its collision hull count once known."""
    return await service.validate_scene_body(body)


@lru_cache(maxsize=None)
def _schema(name: str) -> dict:
    return {"scene": scene_json_schema, "instruction": instruction_json_schema,
            "job": job_request_json_schema}[name]()


@api.get("/schema/scene", tags=["schema"])
async def schema_scene():
    """JSON Schema of a scene."""
    return JSONResponse(_schema("scene"))


@api.get("/schema/instruction", tags=["schema"])
async def schema_instruction():
    """JSON Schema of an instruction."""
    return JSONResponse(_schema("instruction"))


@api.get("/schema/job", tags=["schema"])
async def schema_job():
    """JSON Schema of a job request (POST /v1/jobs body)."""
    return JSONResponse(_schema("job"))


@ops.get("/healthz", tags=["ops"])
async def healthz():
    return {"status": "ok"}


@ops.get("/readyz", tags=["ops"])
async def readyz(request: Request):
    q: AsyncJobQueue = request.app.state.aqueue
    try:
        await q.ensure_group()
        ok = await q.ping()
    except Exception:
        ok = False
    if not ok:
        return JSONResponse({"status": "unavailable", "redis": False}, status_code=503)
    return {"status": "ok", "redis": True}


@ops.get("/metrics", tags=["ops"], dependencies=[Depends(require_api_key)],
         response_class=PlainTextResponse)
def metrics(request: Request):
    return Response(generate_latest(request.app.state.registry), media_type=CONTENT_TYPE_LATEST)


# Models referenced from hand-written request bodies, for the OpenAPI document.
OPENAPI_MODELS = (JobRequest, Scene)
