"""Webhooks: a POST of the final record when a job (or a whole batch) finishes.

Delivery
  The end-of-job Lua script (services.queue) enqueues a delivery for a job that has
  a callback URL, in the same step that finishes the job, keyed by the job id
  (`P:webhook:job:<id>`, created with HSETNX): a job finishes once (first completion
  wins), so a job retried after a worker crash still gets one delivery. A batch with
  a callback URL also gets `batch:<id>` when its last job finishes.

  Due deliveries sit in the sorted set `P:webhooks` (score = when due). Senders
  (a thread in every worker process, and/or `interscene webhooks`) claim one at a
  time with a Lua script that pushes its due time a lease ahead, so two senders never
  post the same delivery at once; a sender that dies mid-POST leaves it to be retried
  when the lease runs out. A failed POST (connection error, timeout, non-2xx) is
  retried after `webhook_backoff_s * 2**(attempt-1)` (capped at
  `webhook_backoff_max_s`) up to `webhook_max_attempts`, then marked failed. The job
  itself is finished before any of this, so a dead receiver never costs a result.

  HTTP delivery is at-least-once (a receiver that processes a POST but answers
  after the timeout gets it again): receivers deduplicate on the
  `X-Interscene-Delivery` header (e.g. "job:<id>"), which is the same for every
  attempt of a delivery.

Request
  POST <callback_url>, body = the JobRecord (or BatchRecord) as JSON, headers:
    Content-Type: application/json
    X-Interscene-Event: job.finished | batch.finished
    X-Interscene-Delivery: job:<id> | batch:<id>
    X-Interscene-Attempt: 1, 2, ...
    X-Interscene-Signature: sha256=<hex of HMAC-SHA256(secret, raw body)>

Secrets (per API key; `secret_for`)
  1. INTERSCENE_WEBHOOK_SECRETS="<api key>=<secret>,..." (or a JSON object; client ids
     are accepted in place of keys; "*" is the secret of every key not listed);
  2. else with INTERSCENE_WEBHOOK_SECRET (a master secret):
     hex(HMAC-SHA256(master, "<client id>"));
  3. else, for a caller with an API key: hex(HMAC-SHA256(api_key, "interscene-webhook-v1")),
     which the caller can compute itself (`interscene.client.webhook_secret(api_key)`);
  4. else (no auth and no secrets configured) the POST is not signed.

Callback URLs (`check_callback_url`)
  http(s) only; INTERSCENE_CALLBACK_ALLOWED_HOSTS (comma-separated host names, or
  ".example.com" for a domain and its subdomains) restricts the hosts when set;
  INTERSCENE_CALLBACK_ALLOW_PRIVATE=0 rejects hosts that are or resolve to loopback,
  private, link-local, multicast or reserved addresses (checked at submit and again
  before each POST). The default allows any http(s) URL, loopback included, for
  local use; a server reachable by untrusted callers should set it to 0.
"""
from __future__ import annotations

import hashlib
import hmac
import ipaddress
import logging
import socket
import threading
import time
from urllib.parse import urlsplit

import httpx
import redis

from services.config import Settings, get_settings

log = logging.getLogger("interscene.webhooks")

USER_AGENT = "interscene-webhooks/1"
DERIVE_LABEL = b"interscene-webhook-v1"

# KEYS: due
# ARGV: now, lease_s, prefix
# Returns false | {member, attempt, url, client}
_LUA_CLAIM = """
local m = redis.call('ZRANGEBYSCORE', KEYS[1], '-inf', ARGV[1], 'LIMIT', 0, 1)
if #m == 0 then return false end
local member = m[1]
local wk = ARGV[3] .. ':webhook:' .. member
if redis.call('EXISTS', wk) == 0 then
  redis.call('ZREM', KEYS[1], member)
  return false
end
redis.call('ZADD', KEYS[1], tonumber(ARGV[1]) + tonumber(ARGV[2]), member)
local attempt = redis.call('HINCRBY', wk, 'attempts', 1)
redis.call('HSET', wk, 'state', 'delivering', 'last_attempt_at', ARGV[1])
return {member, attempt, redis.call('HGET', wk, 'url') or '', redis.call('HGET', wk, 'client') or ''}
"""

# KEYS: due, delivery
# ARGV: member, attempt, outcome (delivered | retry | failed), next_due, http status ('' none),
#       error ('' none), now, ttl
# Returns 1, or 0 when the claim was stale (another sender took the delivery over)
_LUA_DONE = """
if tostring(redis.call('HGET', KEYS[2], 'attempts')) ~= ARGV[2] then return 0 end
if ARGV[5] ~= '' then redis.call('HSET', KEYS[2], 'last_status', ARGV[5]) end
if ARGV[6] ~= '' then redis.call('HSET', KEYS[2], 'last_error', ARGV[6]) end
if ARGV[3] == 'retry' then
  redis.call('ZADD', KEYS[1], tonumber(ARGV[4]), ARGV[1])
  redis.call('HSET', KEYS[2], 'state', 'pending', 'next_at', ARGV[4])
  return 1
end
redis.call('ZREM', KEYS[1], ARGV[1])
redis.call('HSET', KEYS[2], 'state', ARGV[3], 'finished_at', ARGV[7])
if ARGV[3] == 'delivered' then redis.call('HDEL', KEYS[2], 'last_error') end
redis.call('EXPIRE', KEYS[2], tonumber(ARGV[8]))
return 1
"""


# ---------------------------------------------------------------------------
# Secrets and signatures
# ---------------------------------------------------------------------------


def _client_id(key: str) -> str:
    return hashlib.sha256(key.encode()).hexdigest()[:16]


def derived_secret(api_key: str) -> str:
    """The default secret of an API key when none is configured: the caller can
    compute it from its own key."""
    return hmac.new(api_key.encode(), DERIVE_LABEL, hashlib.sha256).hexdigest()


def secret_for(client: str, settings: Settings | None = None) -> bytes | None:
    """The signing secret for a caller (its client id; '' or '-' without auth)."""
    s = settings or get_settings()
    cid = client if client not in ("", "-") else "-"
    mapping = dict(s.webhook_secrets)
    for key, secret in mapping.items():
        if key != "*" and (key == cid or (cid != "-" and _client_id(key) == cid)):
            return secret.encode()
    if "*" in mapping:
        return mapping["*"].encode()
    if s.webhook_secret:
        return hmac.new(s.webhook_secret.encode(), cid.encode(), hashlib.sha256).hexdigest().encode()
    if cid != "-":
        for key in s.api_keys:
            if _client_id(key) == cid:
                return derived_secret(key).encode()
    return None


def sign(secret: bytes | str, body: bytes) -> str:
    if isinstance(secret, str):
        secret = secret.encode()
    return "sha256=" + hmac.new(secret, body, hashlib.sha256).hexdigest()


def verify(secret: bytes | str, body: bytes, header: str | None) -> bool:
    """True when `header` (X-Interscene-Signature) signs `body` with `secret`."""
    if not header:
        return False
    return hmac.compare_digest(sign(secret, body), header.strip())


# ---------------------------------------------------------------------------
# Callback URL policy
# ---------------------------------------------------------------------------


def _ip_is_private(ip: ipaddress.IPv4Address | ipaddress.IPv6Address) -> bool:
    if isinstance(ip, ipaddress.IPv6Address) and ip.ipv4_mapped is not None:
        ip = ip.ipv4_mapped
    return (ip.is_private or ip.is_loopback or ip.is_link_local or ip.is_multicast or ip.is_reserved
            or ip.is_unspecified or not ip.is_global)


def _host_allowed(host: str, allowed: tuple[str, ...]) -> bool:
    host = host.lower().rstrip(".")
    for a in allowed:
        a = a.lower().rstrip(".")
        if a.startswith("."):
            if host == a[1:] or host.endswith(a):
                return True
        elif host == a:
            return True
    return False


def check_callback_url(url: str, settings: Settings | None = None, *, resolve: bool = True) -> str | None:
    """Why the server will not call `url` (None: it will). May resolve the host
    (blocking) when private addresses are disallowed."""
    s = settings or get_settings()
    try:
        u = urlsplit(url)
        host = u.hostname
        u.port
    except ValueError as exc:
        return f"is not a valid URL ({exc})"
    if u.scheme not in ("http", "https") or not host:
        return "must be an http:// or https:// URL with a host"
    if s.callback_allowed_hosts and not _host_allowed(host, s.callback_allowed_hosts):
        return f"host {host!r} is not in this server's callback allow-list"
    if s.callback_allow_private:
        return None
    try:
        ips = [ipaddress.ip_address(host)]
    except ValueError:
        if host.lower() in ("localhost", "localhost.localdomain") or host.lower().endswith(".localhost"):
            return f"host {host!r} is a loopback name; private callback addresses are not allowed here"
        if not resolve:
            return None
        try:
            infos = socket.getaddrinfo(host, u.port or (443 if u.scheme == "https" else 80),
                                       type=socket.SOCK_STREAM)
        except OSError as exc:
            return f"host {host!r} does not resolve ({exc})"
        ips = [ipaddress.ip_address(i[4][0].split("%")[0]) for i in infos]
    for ip in ips:
        if _ip_is_private(ip):
            return f"host {host!r} is (or resolves to) the non-public address {ip}; not allowed here"
    return None


# ---------------------------------------------------------------------------
# Sender
# ---------------------------------------------------------------------------


def delivery_key(queue, member: str) -> str:
    return f"{queue.settings.key_prefix}:webhook:{member}"


def due_key(queue) -> str:
    return f"{queue.settings.key_prefix}:webhooks"


def delivery_state(queue, member: str) -> dict | None:
    """The stored state of a delivery ("job:<id>" / "batch:<id>"), or None."""
    raw = queue.r.hgetall(delivery_key(queue, member))
    return _state(member, raw) if raw else None


async def adelivery_state(aqueue, member: str) -> dict | None:
    raw = await aqueue.r.hgetall(delivery_key(aqueue, member))
    return _state(member, raw) if raw else None


def _state(member: str, raw: dict) -> dict:
    def num(k):
        v = raw.get(k)
        return float(v) if v not in (None, "") else None

    return {"delivery": member, "state": raw.get("state"), "attempts": int(raw.get("attempts") or 0),
            "url": raw.get("url"), "last_status": int(raw["last_status"]) if raw.get("last_status") else None,
            "last_error": raw.get("last_error") or None, "created_at": num("created_at"),
            "last_attempt_at": num("last_attempt_at"), "next_at": num("next_at"), "finished_at": num("finished_at")}


def backoff_s(attempt: int, settings: Settings) -> float:
    return min(float(settings.webhook_backoff_s) * (2 ** max(0, attempt - 1)), float(settings.webhook_backoff_max_s))


class WebhookSender:
    """Delivers due webhooks until stopped. Thread-safe to run several (in one or
    many processes): claims are atomic in Redis."""

    def __init__(self, queue=None, settings: Settings | None = None, name: str = "webhooks"):
        from services.queue import JobQueue

        self.settings = settings or get_settings()
        self.queue = queue or JobQueue(settings=self.settings)
        self.name = name
        self._claim = self.queue.r.register_script(_LUA_CLAIM)
        self._done = self.queue.r.register_script(_LUA_DONE)
        self._stop = threading.Event()
        self._drain_until = 0.0
        self._http = httpx.Client(timeout=self.settings.webhook_timeout_s, follow_redirects=False,
                                  headers={"User-Agent": USER_AGENT})
        self.sent = 0
        self.failed_attempts = 0

    def stop(self, drain_s: float = 0.0) -> None:
        """Stop the loop; with drain_s, first deliver what is due now for up to that long."""
        self._drain_until = time.monotonic() + max(0.0, drain_s)
        self._stop.set()

    def close(self) -> None:
        self._http.close()

    def body_for(self, member: str) -> tuple[str, bytes] | None:
        """(event, JSON body) of a delivery, None when the record is gone."""
        kind, _, ident = member.partition(":")
        if kind == "job":
            from services.queue import record_from_hash

            raw = self.queue.get_raw(ident)
            return ("job.finished", record_from_hash(raw).model_dump_json().encode()) if raw else None
        if kind == "batch":
            from services.batches import get_batch

            rec = get_batch(self.queue, ident)
            return ("batch.finished", rec.model_dump_json().encode()) if rec else None
        return None

    def run_once(self) -> bool:
        """Deliver at most one due webhook. Returns whether one was claimed."""
        s = self.settings
        now = claimed_at = time.time()
        got = self._claim(keys=[due_key(self.queue)], args=[repr(now), repr(float(s.webhook_lease_s)),
                                                             s.key_prefix])
        if not got:
            return False
        member, attempt, url, client = got[0], int(got[1]), got[2], got[3]
        status, error = self._post(member, attempt, url, client)
        now = time.time()
        if status is not None and 200 <= status < 300:
            outcome, nxt = "delivered", 0.0
            self.sent += 1
        else:
            self.failed_attempts += 1
            permanent = error is not None and error.startswith("not allowed:")
            if permanent or attempt >= s.webhook_max_attempts or error == "record expired":
                outcome, nxt = "failed", 0.0
            else:
                outcome, nxt = "retry", now + backoff_s(attempt, s)
            log.info("webhook %s attempt %d to %s failed (%s)%s", member, attempt, _redact(url),
                     error or f"HTTP {status}", f"; retry in {nxt - now:.1f} s" if outcome == "retry" else "")
        keys = [due_key(self.queue), delivery_key(self.queue, member)]
        args = [member, attempt, outcome, repr(nxt), "" if status is None else str(status),
                (error or "")[:500], repr(now), s.finished_ttl_s]
        # Recording the outcome must survive a short Redis outage: a POST that was
        # delivered but not recorded is posted again when the lease runs out (a
        # duplicate for the receiver). Retry while the lease still holds it.
        give_up = claimed_at + 0.9 * float(s.webhook_lease_s)
        wait = 0.1
        while True:
            try:
                self._done(keys=keys, args=args)
                return True
            except redis.RedisError:
                if time.time() + wait >= give_up:
                    raise
                time.sleep(wait)
                wait = min(wait * 2, 1.0)

    def _post(self, member: str, attempt: int, url: str, client: str) -> tuple[int | None, str | None]:
        s = self.settings
        why = check_callback_url(url, s) if (not s.callback_allow_private or s.callback_allowed_hosts) else None
        if why:
            return None, f"not allowed: callback_url {why}"
        body = self.body_for(member)
        if body is None:
            return None, "record expired"
        event, data = body
        headers = {"Content-Type": "application/json", "X-Interscene-Event": event,
                   "X-Interscene-Delivery": member, "X-Interscene-Attempt": str(attempt)}
        secret = secret_for(client, s)
        if secret is not None:
            headers["X-Interscene-Signature"] = sign(secret, data)
        try:
            r = self._http.post(url, content=data, headers=headers)
        except httpx.HTTPError as exc:
            return None, f"{type(exc).__name__}: {exc}"[:500]
        if 200 <= r.status_code < 300:
            return r.status_code, None
        return r.status_code, f"HTTP {r.status_code}"

    def run(self) -> None:
        """Loop until stop(): deliver what is due, else sleep webhook_poll_s."""
        poll = max(0.05, float(self.settings.webhook_poll_s))
        backoff = poll
        while True:
            if self._stop.is_set():  # draining: what is due now, then leave
                try:
                    if time.monotonic() >= self._drain_until or not self.run_once():
                        return
                except Exception:
                    return
                continue
            try:
                busy = self.run_once()
                backoff = poll
            except Exception as exc:  # Redis down, a bug: never take the worker with it
                log.warning("webhook sender %s: %s", self.name, exc)
                busy = False
                backoff = min(backoff * 2, 10.0)
            if not busy:
                self._stop.wait(backoff)


def _redact(url: str) -> str:
    try:
        u = urlsplit(url)
        return f"{u.scheme}://{u.hostname}{':' + str(u.port) if u.port else ''}{u.path}"
    except ValueError:
        return "<bad url>"


def start_sender_thread(settings: Settings | None = None, name: str = "webhooks") -> WebhookSender:
    """A WebhookSender on a daemon thread (stop it with .stop())."""
    sender = WebhookSender(settings=settings, name=name)
    t = threading.Thread(target=_run_and_close, args=(sender,), name=f"webhook-sender-{name}", daemon=True)
    sender.thread = t  # type: ignore[attr-defined]
    t.start()
    return sender


def _run_and_close(sender: WebhookSender) -> None:
    try:
        sender.run()
    finally:
        sender.close()


def run_webhooks(settings: Settings | None = None) -> int:
    """`interscene webhooks`: a standalone sender until SIGTERM/SIGINT."""
    import os
    import signal

    logging.basicConfig(level=os.environ.get("INTERSCENE_LOG_LEVEL", "INFO"),
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    sender = WebhookSender(settings=settings, name=f"{socket.gethostname()}-{os.getpid()}")

    def on_signal(signum, frame):
        sender.stop()

    signal.signal(signal.SIGTERM, on_signal)
    signal.signal(signal.SIGINT, on_signal)
    log.info("webhook sender %s started", sender.name)
    try:
        sender.run()
    finally:
        sender.close()
        sender.queue.close()
    return 0


__all__ = ["WebhookSender", "start_sender_thread", "run_webhooks", "secret_for", "derived_secret", "sign",
           "verify", "check_callback_url", "delivery_state", "adelivery_state", "backoff_s"]
