"""Per-caller quotas: jobs queued, jobs running at once, simulated seconds a day.

Limits come from settings (`INTERSCENE_QUOTA_MAX_QUEUED`, `INTERSCENE_QUOTA_MAX_RUNNING`,
`INTERSCENE_QUOTA_SIM_SECONDS_PER_DAY`; 0 = unlimited) with per-key overrides in
`INTERSCENE_QUOTAS`, a JSON object keyed by API key (or its client id, or "*" for
everyone):

    INTERSCENE_QUOTAS='{"key-of-team-a": {"max_queued": 500, "sim_seconds_per_day": 36000}}'

Accounting lives in Redis and is changed only inside the queue's Lua scripts
(services.queue), so concurrent submits cannot pass a limit together:

- submit (one job or a whole batch, all or nothing): the caller's queued-jobs set and
  its simulated seconds of the UTC day are checked and the job ids / the reserved
  seconds added in the same script; over a limit nothing is queued and the API
  answers 429 with Retry-After;
- a worker starting a job moves it from the queued to the running set; a caller at
  its running-jobs limit has the job put at the back of the queue instead ("deferred");
- the end of a job (succeeded, failed, canceled, given up) removes it from both sets
  and replaces the seconds reserved at submit (the job's max_seconds, else
  `estimate_sim_seconds`) with the seconds it actually simulated (0 for a job that
  never ran), on the day the reservation was made.
"""
from __future__ import annotations

import hashlib
import math
import time
from datetime import datetime, timedelta, timezone
from typing import Any

from services.config import Settings, get_settings
from services.queue import Account, QuotaExceeded

ANONYMOUS = "-"  # the accounting id of callers when API keys are off
WALK_SPEED = 1.0  # m/s, for estimates only
ACTION_OVERHEAD_S = 2.0  # start/stop of a walk
SIT_S = 5.0
GET_UP_S = 4.0
DAY_TTL_S = 3 * 24 * 3600

__all__ = ["ANONYMOUS", "Account", "QuotaExceeded", "client_id_for", "accounting_id", "limits_for",
           "account_for", "utc_day", "seconds_to_next_day", "estimate_sim_seconds", "retry_after",
           "usage", "ausage"]


def client_id_for(key: str) -> str:
    """The id a caller is known by (same as api.auth.client_id_for)."""
    return hashlib.sha256(key.encode()).hexdigest()[:16]


def accounting_id(client: str) -> str:
    return client or ANONYMOUS


def limits_for(client: str, settings: Settings | None = None) -> dict[str, float]:
    """{max_queued, max_running, sim_seconds_per_day} for a client id (0 = unlimited)."""
    s = settings or get_settings()
    limits: dict[str, float] = {"max_queued": s.quota_max_queued, "max_running": s.quota_max_running,
                                "sim_seconds_per_day": s.quota_sim_seconds_per_day}
    if not s.quota_overrides:
        return limits
    over = dict(s.quota_overrides)
    if "*" in over:
        limits.update(dict(over["*"]))
    cid = accounting_id(client)
    for key, pairs in s.quota_overrides:
        if key == cid or (key != "*" and client and client_id_for(key) == client):
            limits.update(dict(pairs))
    return limits


def utc_day(now: float | None = None) -> str:
    return datetime.fromtimestamp(time.time() if now is None else now, timezone.utc).strftime("%Y-%m-%d")


def seconds_to_next_day(now: float | None = None) -> int:
    t = datetime.fromtimestamp(time.time() if now is None else now, timezone.utc)
    nxt = (t + timedelta(days=1)).replace(hour=0, minute=0, second=0, microsecond=0)
    return max(1, math.ceil((nxt - t).total_seconds()))


def account_for(client: str, settings: Settings | None = None, now: float | None = None) -> Account:
    lim = limits_for(client, settings)
    return Account(client=accounting_id(client), max_queued=int(lim["max_queued"]),
                   max_running=int(lim["max_running"]), sim_seconds_per_day=float(lim["sim_seconds_per_day"]),
                   day=utc_day(now), day_ttl_s=DAY_TTL_S)


def _xy(v: Any) -> tuple[float, float]:
    return float(v[0]), float(v[1])


def estimate_sim_seconds(scene, instruction, options=None, settings: Settings | None = None) -> float:
    """Simulated seconds a job is charged at submit: its `max_seconds`, else a rough
    estimate from the instruction (straight-line walks at 1 m/s plus a margin per
    action, sitting and getting up a few seconds, idles as given), capped at the
    server's simulated-time limit. Replaced by the actual seconds when it ends."""
    s = settings or get_settings()
    cap = float(s.max_sim_seconds)
    if options is not None and getattr(options, "max_seconds", None) is not None:
        return min(float(options.max_seconds), cap)
    pos = _xy(scene.character.position)
    objects = {o.id: o for o in scene.objects}
    total = 0.0
    for act in instruction.actions:
        kind = act.do
        if kind == "idle":
            total += float(act.seconds)
        elif kind == "get_up":
            total += GET_UP_S
        elif kind in ("walk_to", "sit"):
            target = None
            if getattr(act, "position", None) is not None:
                target = _xy(act.position)
            elif getattr(act, "object", None) in objects:
                target = _xy(objects[act.object].pose.position)
            if target is not None:
                total += math.dist(pos, target) / WALK_SPEED
                pos = target
            total += ACTION_OVERHEAD_S + (SIT_S if kind == "sit" else 0.0)
        elif kind == "follow":
            pts = [pos] + [_xy(p) for p in act.path]
            total += sum(math.dist(a, b) for a, b in zip(pts, pts[1:])) / WALK_SPEED + ACTION_OVERHEAD_S
            pos = pts[-1]
        else:
            total += ACTION_OVERHEAD_S
    return round(min(max(total, 0.0), cap), 3)


def retry_after(exc: QuotaExceeded, active_jobs: int, settings: Settings | None = None,
                now: float | None = None) -> int:
    """Seconds to suggest in Retry-After. A full queue drains as jobs run; a used-up
    day comes back at the next UTC midnight, or sooner when unfinished jobs hold
    reservations that their real run times will give back."""
    s = settings or get_settings()
    short = max(1, int(s.quota_retry_after_s))
    if exc.limit == "max_queued":
        return short
    to_midnight = seconds_to_next_day(now)
    if active_jobs > 0:
        return min(short, to_midnight)
    return to_midnight


def _usage_record(client: str, queued: int, running: int, used: Any, settings: Settings, now: float):
    from services.schemas import UsageRecord

    return UsageRecord(client=accounting_id(client), queued=int(queued), running=int(running),
                       sim_seconds_today=round(float(used or 0.0), 3), day=utc_day(now),
                       resets_in_s=seconds_to_next_day(now), limits=limits_for(client, settings))


def _usage_keys(queue, client: str, now: float) -> tuple[str, str, str]:
    cid = accounting_id(client)
    return (queue.client_key(cid, "queued"), queue.client_key(cid, "running"),
            queue.usage_key(cid, utc_day(now)))


def usage(queue, client: str, now: float | None = None):
    """UsageRecord of a client from a JobQueue."""
    now = time.time() if now is None else now
    qk, rk, uk = _usage_keys(queue, client, now)
    pipe = queue.r.pipeline(transaction=False)
    pipe.scard(qk)
    pipe.scard(rk)
    pipe.get(uk)
    q, r, used = pipe.execute()
    return _usage_record(client, q, r, used, queue.settings, now)


async def ausage(queue, client: str, now: float | None = None):
    """UsageRecord of a client from an AsyncJobQueue."""
    now = time.time() if now is None else now
    qk, rk, uk = _usage_keys(queue, client, now)
    pipe = queue.r.pipeline(transaction=False)
    pipe.scard(qk)
    pipe.scard(rk)
    pipe.get(uk)
    q, r, used = await pipe.execute()
    return _usage_record(client, q, r, used, queue.settings, now)
