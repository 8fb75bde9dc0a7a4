"""Webhook delivery state: GET /v1/jobs/{id}/webhook and /v1/batches/{id}/webhook
(services.webhooks)."""
from __future__ import annotations

from fastapi import APIRouter, Depends, Request

from api import service
from api.auth import require_api_key
from services.webhooks import adelivery_state

router = APIRouter(prefix="/v1", dependencies=[Depends(require_api_key)], tags=["webhooks"])

_DOC = {401: {"description": "missing or invalid API key"},
        404: {"description": "no delivery: no callback_url, not finished yet, or expired"},
        200: {"description": "state (pending | delivering | delivered | failed), attempts, last_status, "
                             "last_error, times"}}


async def _state(request: Request, kind: str, ident: str) -> dict:
    if not service.JOB_ID_RE.match(ident):
        raise service.NotFound(f"{kind} {ident!r} not found")
    st = await adelivery_state(request.app.state.aqueue, f"{kind}:{ident}")
    if st is None:
        raise service.NotFound(f"no webhook delivery for {kind} {ident} (no callback_url, not finished yet, "
                               f"or expired)")
    return st


@router.get("/jobs/{job_id}/webhook", responses=_DOC)
async def job_webhook(job_id: str, request: Request):
    """The state of the job's webhook delivery."""
    return await _state(request, "job", job_id)


@router.get("/batches/{batch_id}/webhook", responses=_DOC)
async def batch_webhook(batch_id: str, request: Request):
    """The state of the batch's own webhook (sent when its last job finished)."""
    return await _state(request, "batch", batch_id)
