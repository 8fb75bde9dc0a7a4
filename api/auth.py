"""Bearer API keys. Active when settings.api_keys (env INTERSCENE_API_KEYS,
comma-separated) is non-empty or settings.api_keys_file (env
INTERSCENE_API_KEYS_FILE) is set. Keys are compared in constant time and never
logged; the caller is identified downstream only by a hash of its key.

Rotation without a restart: keys listed in INTERSCENE_API_KEYS_FILE (one per line
or comma-separated; blank lines and `#` comments ignored) are re-read whenever the
file changes (its mtime, size or inode; checked with one stat() per request, so
an atomic rename of a new file takes effect on the next request). The accepted set
is the environment's keys plus the file's. A file that cannot be read keeps the
keys last read from it (and logs that, without the keys); one never read accepts
no key from it (fail closed).
"""
from __future__ import annotations

import hashlib
import hmac
import logging
import os
import threading

from fastapi import HTTPException, Request

log = logging.getLogger("interscene.auth")


def client_id_for(key: str) -> str:
    return hashlib.sha256(key.encode()).hexdigest()[:16]


def check_key(presented: str, keys: tuple[str, ...]) -> bool:
    ok = False
    p = presented.encode()
    for k in keys:  # no early exit: time does not depend on which key matched
        ok |= hmac.compare_digest(p, k.encode())
    return ok


def parse_keys_file(text: str) -> tuple[str, ...]:
    out: list[str] = []
    for line in text.splitlines():
        line = line.split("#", 1)[0]
        out.extend(part.strip() for part in line.split(",") if part.strip())
    return tuple(dict.fromkeys(out))


class KeyRing:
    """The accepted keys: static ones plus those of a file re-read on change."""

    def __init__(self, static: tuple[str, ...] = (), path: str = ""):
        self.static = tuple(static)
        self.path = path
        self._sig: tuple | None = None
        self._file_keys: tuple[str, ...] = ()
        self._lock = threading.Lock()
        self._warned = False
        if path:
            self._refresh()

    @property
    def enabled(self) -> bool:
        return bool(self.static) or bool(self.path)

    def _refresh(self) -> None:
        try:
            st = os.stat(self.path)
        except OSError as exc:
            if not self._warned:
                log.warning("API keys file %s cannot be read (%s); keeping the keys last read from it",
                            self.path, exc.strerror)
                self._warned = True
            return
        sig = (st.st_mtime_ns, st.st_size, st.st_ino)
        if sig == self._sig:
            return
        with self._lock:
            if sig == self._sig:
                return
            try:
                with open(self.path, encoding="utf-8") as f:
                    keys = parse_keys_file(f.read())
            except (OSError, UnicodeDecodeError) as exc:
                log.warning("API keys file %s cannot be read (%s); keeping the keys last read from it",
                            self.path, type(exc).__name__)
                return
            self._file_keys, self._sig, self._warned = keys, sig, False
            log.info("API keys file %s loaded: %d key(s)", self.path, len(keys))

    def keys(self) -> tuple[str, ...]:
        if self.path:
            self._refresh()
        return self.static + self._file_keys


def keyring_for(app) -> KeyRing:
    ring = getattr(app.state, "keyring", None)
    if ring is None:
        s = app.state.settings
        ring = KeyRing(s.api_keys, getattr(s, "api_keys_file", ""))
        app.state.keyring = ring
    return ring


async def require_api_key(request: Request) -> str:
    """FastAPI dependency. Returns a client id ('' when auth is off)."""
    ring = keyring_for(request.app)
    if not ring.enabled:
        request.state.client = ""
        return ""
    keys = ring.keys()
    header = request.headers.get("authorization", "")
    scheme, _, token = header.partition(" ")
    token = token.strip()
    if scheme.lower() != "bearer" or not token or not check_key(token, keys):
        raise HTTPException(status_code=401, detail="missing or invalid API key",
                            headers={"WWW-Authenticate": "Bearer"})
    request.state.client = client_id_for(token)
    return request.state.client
