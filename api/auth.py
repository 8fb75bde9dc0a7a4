"""Bearer API keys. Active only when settings.api_keys (env INTERSCENE_API_KEYS,
comma-separated) is non-empty. Keys are compared in constant time and never
logged; the caller is identified downstream only by a hash of its key."""
from __future__ import annotations

import hashlib
import hmac

from fastapi import HTTPException, Request


def client_id_for(key: str) -> str:
    return hashlib.sha256(key.encode()).hexdigest()[:16]


def check_key(presented: str, keys: tuple[str, ...]) -> bool:
    ok = False
    p = presented.encode()
    for k in keys:  # no early exit: time does not depend on which key matched
        ok |= hmac.compare_digest(p, k.encode())
    return ok


async def require_api_key(request: Request) -> str:
    """FastAPI dependency. Returns a client id ('' when auth is off)."""
    keys = request.app.state.settings.api_keys
    if not keys:
        request.state.client = ""
        return ""
    header = request.headers.get("authorization", "")
    scheme, _, token = header.partition(" ")
    token = token.strip()
    if scheme.lower() != "bearer" or not token or not check_key(token, keys):
        raise HTTPException(status_code=401, detail="missing or invalid API key",
                            headers={"WWW-Authenticate": "Bearer"})
    request.state.client = client_id_for(token)
    return request.state.client
