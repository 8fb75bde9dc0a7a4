"""One call for the worker, in-process or over HTTP:

    plan(scene, goal, start=None, options=None, url=None) -> PlanResult

With `url=None` the request is validated and planned in this process (the same
handler the service runs); with a url it is POSTed to `{url}/v1/plan`. Both ways
return a `PlanResult` and raise the same errors: `PlanningError` (the service's
409), `InputError` (422; `.errors` on the exception lists every problem when
there were several) or, for HTTP trouble, `PlannerUnavailable`.
"""
from __future__ import annotations

from typing import Any, Sequence

from planner.errors import PlanningError
from planner.plan import PlanResult
from services.errors import InputError


class PlannerUnavailable(RuntimeError):
    """The planner service could not be reached or answered unexpectedly."""


def _goal_payload(goal: Any) -> dict:
    if hasattr(goal, "model_dump"):
        goal = goal.model_dump(exclude_none=True)
    if isinstance(goal, str):
        return {"object": goal}
    if isinstance(goal, dict):
        if "position" in goal and "point" not in goal:
            goal = {**{k: v for k, v in goal.items() if k != "position"}, "point": goal["position"]}
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in goal.items() if v is not None}
    goal = list(goal)
    if goal and isinstance(goal[0], (list, tuple)):
        return {"path": [[float(v) for v in p] for p in goal]}
    return {"point": [float(v) for v in goal]}


def _options_payload(options: Any) -> dict:
    if options is None:
        return {}
    if hasattr(options, "model_dump"):
        return options.model_dump(exclude_none=True)
    if hasattr(options, "__dataclass_fields__"):
        from dataclasses import asdict

        return asdict(options)
    return {k: v for k, v in dict(options).items() if v is not None}


def build_payload(scene: Any, goal: Any, start: Sequence[float] | None = None, options: Any = None,
                  *, for_json: bool = False) -> dict:
    if for_json and hasattr(scene, "model_dump"):
        scene = scene.model_dump(mode="json", exclude_none=True)
    payload: dict = {"scene": scene, "goal": _goal_payload(goal)}
    if start is not None:
        payload["start"] = [float(start[0]), float(start[1])]
    opts = _options_payload(options)
    if opts:
        payload["options"] = opts
    return payload


def _input_error(errors: list[dict]) -> InputError:
    first = errors[0] if errors else {"loc": [], "msg": "invalid request"}
    exc = InputError(list(first.get("loc", [])), str(first.get("msg", "invalid request")))
    exc.errors = errors  # type: ignore[attr-defined]
    return exc


def plan(scene: Any, goal: Any, start: Sequence[float] | None = None, options: Any = None, *,
         url: str | None = None, timeout: float = 60.0) -> PlanResult:
    """Plan one walk. `scene`: dict or `services.schemas.Scene`; `goal`: [x, y],
    {"point": [x, y]}, an object id, {"object": id}, or waypoints [[x, y], ...] /
    {"path": [...]} to walk through in order; `options`: dict or
    `PlanOptions` (speed, accel, dt, cell_size, radius, ...)."""
    if url is None:
        from planner.service import RequestInvalid, handle_plan

        try:
            return handle_plan(build_payload(scene, goal, start, options))
        except RequestInvalid as exc:
            raise _input_error(exc.errors) from None
    import httpx

    payload = build_payload(scene, goal, start, options, for_json=True)
    try:
        resp = httpx.post(url.rstrip("/") + "/v1/plan", json=payload, timeout=timeout)
    except httpx.HTTPError as exc:
        raise PlannerUnavailable(f"planner service at {url} failed: {exc}") from exc
    try:
        body = resp.json()
    except ValueError:
        body = None
    if resp.status_code == 200 and isinstance(body, dict):
        return PlanResult.from_dict(body)
    detail = body.get("detail") if isinstance(body, dict) else None
    if resp.status_code == 409 and isinstance(detail, dict) and "kind" in detail:
        raise PlanningError(detail["kind"], str(detail.get("msg", "")))
    if resp.status_code == 422 and isinstance(detail, list):
        raise _input_error(detail)
    raise PlannerUnavailable(f"planner service at {url} answered {resp.status_code}: {str(body)[:300]}")


__all__ = ["plan", "build_payload", "PlannerUnavailable"]
