"""Batch routes: POST/GET/DELETE /v1/batches, and `install(app)`, which adds these
and the other pipeline-integration routers (api.usage, api.webhooks) plus the 429
answer for quota errors to the app.

    POST   /v1/batches        one scene + instruction(s) and/or seeds -> one job each (202, BatchRecord)
    GET    /v1/batches/{id}   counts per status and the job ids
    DELETE /v1/batches/{id}   cancel every unfinished job (queued: at once; running: by their workers)
"""
from __future__ import annotations

from fastapi import APIRouter, Depends, FastAPI, Request
from fastapi.responses import JSONResponse

from api import service
from api.auth import require_api_key
from services import batches as B
from services import quotas
from services.queue import QuotaExceeded
from services.schemas import BatchRecord, BatchRequest, FieldError, SceneValidationError, parse_batch_request

router = APIRouter(prefix="/v1", dependencies=[Depends(require_api_key)], tags=["batches"])

ERRORS = {
    401: {"description": "missing or invalid API key"},
    422: {"description": 'invalid input: {"detail": [{"loc": [...], "msg": "..."}]}'},
}

_SUBMIT_DOC = {
    "requestBody": {"required": True, "description": "scene + instruction or instructions + seeds + options",
                    "content": {"application/json": {"schema": {"$ref": "#/components/schemas/BatchRequest"}}}},
    "parameters": [{"name": "Idempotency-Key", "in": "header", "required": False,
                    "schema": {"type": "string", "maxLength": 255},
                    "description": "repeat a batch submit safely: the same key returns the same batch for 24 h"}],
}


def _parse(body: bytes) -> BatchRequest:
    return parse_batch_request(service.decode_json_body(body))


def _check_fits(req: BatchRequest, account, reserve_total: float) -> None:
    """A batch that could never be accepted is a 422, not a 429 to retry forever."""
    n = len(req.instruction_list()) * len(req.seed_list())
    if account.max_queued and n > account.max_queued:
        raise SceneValidationError([FieldError(
            loc=["seeds"], type="quota", msg=f"the batch has {n} jobs; this API key may have at most "
                                             f"{account.max_queued} queued: split it")])
    if account.sim_seconds_per_day and reserve_total > account.sim_seconds_per_day:
        raise SceneValidationError([FieldError(
            loc=["options", "max_seconds"], type="quota",
            msg=f"the batch reserves {reserve_total:g} simulated seconds; this API key has "
                f"{account.sim_seconds_per_day:g} a day: lower options.max_seconds or split it")])


@router.post("/batches", status_code=202, response_model=BatchRecord, openapi_extra=_SUBMIT_DOC,
             responses={**ERRORS, 409: {"description": "Idempotency-Key reused with a different body"},
                        429: {"description": "over a quota; see Retry-After"}})
async def create_batch(request: Request):
    """Fan one scene out into jobs: every instruction x every seed. The scene is
    stored (and built by each worker) once for the whole batch."""
    aq = request.app.state.aqueue
    settings = aq.settings
    body = await request.body()
    idem = request.headers.get("idempotency-key")
    if idem is not None and not service.IDEMPOTENCY_KEY_RE.match(idem):
        raise SceneValidationError([FieldError(
            loc=["header", "Idempotency-Key"], msg="must be 1-255 printable ASCII characters without spaces")])
    client = getattr(request.state, "client", "")
    req = await service._cpu(_parse, body)
    await service.check_meshes(req.scene, req.instruction_list())
    await service.check_seat_numbers(req.scene, [(["instruction"], req.instruction)] if req.instruction is not None
                                     else [(["instructions", k], ins) for k, ins in enumerate(req.instructions or [])])
    if req.callback_url:
        await service.check_callback(req.callback_url, settings, ["callback_url"])
    account = quotas.account_for(client, settings)

    def reserve(scene, instruction, options):
        return quotas.estimate_sim_seconds(scene, instruction, options, settings)

    total = sum(reserve(req.scene, ins, req.options) for ins in req.instruction_list()) * len(req.seed_list())
    _check_fits(req, account, total)
    try:
        batch_id, created = await B.asubmit_batch(aq, req, idem, client, account, reserve)
    except QuotaExceeded as exc:
        await service.explain_quota(aq, exc, client)
        raise
    rec = await B.aget_batch(aq, batch_id)
    if rec is None:  # an idempotent replay of a batch that expired meanwhile
        raise service.NotFound(f"batch {batch_id} not found (expired)")
    headers = {"Location": f"/v1/batches/{batch_id}"}
    if not created:
        headers["Idempotent-Replayed"] = "true"
    return JSONResponse(rec.model_dump(mode="json"), status_code=202, headers=headers)


async def _get(request: Request, batch_id: str) -> BatchRecord:
    if not service.JOB_ID_RE.match(batch_id):
        raise service.NotFound(f"batch {batch_id!r} not found")
    rec = await B.aget_batch(request.app.state.aqueue, batch_id)
    if rec is None:
        raise service.NotFound(f"batch {batch_id!r} not found (unknown or expired)")
    return rec


@router.get("/batches/{batch_id}", response_model=BatchRecord,
            responses={**ERRORS, 404: {"description": "unknown or expired batch"}})
async def get_batch(batch_id: str, request: Request):
    """The batch: jobs per status, job ids in batch_index order, metadata."""
    return await _get(request, batch_id)


@router.delete("/batches/{batch_id}", response_model=BatchRecord,
               responses={**ERRORS, 404: {"description": "unknown or expired batch"}})
async def cancel_batch(batch_id: str, request: Request):
    """Cancel every unfinished job of the batch: queued ones at once, running ones
    are stopped by their workers shortly (they show as running until then)."""
    if not service.JOB_ID_RE.match(batch_id):
        raise service.NotFound(f"batch {batch_id!r} not found")
    res = await B.acancel_batch(request.app.state.aqueue, batch_id)
    if res is None:
        raise service.NotFound(f"batch {batch_id!r} not found (unknown or expired)")
    return await _get(request, batch_id)


def install(app: FastAPI) -> None:
    """Add the batch, usage and webhook routers and the quota (429) handler."""
    from api.usage import router as usage_router
    from api.webhooks import router as webhooks_router

    app.include_router(router)
    app.include_router(usage_router)
    app.include_router(webhooks_router)

    base_openapi = app.openapi

    def openapi():
        if app.openapi_schema:
            return app.openapi_schema
        schema = base_openapi()
        comps = schema.setdefault("components", {}).setdefault("schemas", {})
        for model in OPENAPI_MODELS:
            s = model.model_json_schema(ref_template="#/components/schemas/{model}")
            for name, sub in s.pop("$defs", {}).items():
                comps.setdefault(name, sub)
            comps.setdefault(model.__name__, s)
        app.openapi_schema = schema
        return schema

    app.openapi = openapi

    @app.exception_handler(QuotaExceeded)
    async def _quota(request: Request, exc: QuotaExceeded):
        ra = int(getattr(exc, "retry_after", 0) or app.state.settings.quota_retry_after_s)
        return JSONResponse({"detail": str(exc), "limit": exc.limit, "current": exc.current, "allowed": exc.allowed,
                             "requested": exc.requested, "retry_after_s": ra},
                            status_code=429, headers={"Retry-After": str(ra)})


OPENAPI_MODELS = (BatchRequest,)
