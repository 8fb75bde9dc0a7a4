"""GET /v1/usage: the caller's quota usage and limits (services.quotas)."""
from __future__ import annotations

from fastapi import APIRouter, Depends, Request

from api.auth import require_api_key
from services import quotas
from services.schemas import UsageRecord

router = APIRouter(prefix="/v1", dependencies=[Depends(require_api_key)], tags=["usage"])


@router.get("/usage", response_model=UsageRecord, responses={401: {"description": "missing or invalid API key"}})
async def get_usage(request: Request):
    """Jobs queued and running, simulated seconds reserved or used today (UTC), and
    this API key's limits (0 = unlimited). Submits over a limit get 429 with
    Retry-After."""
    return await quotas.ausage(request.app.state.aqueue, getattr(request.state, "client", ""))
