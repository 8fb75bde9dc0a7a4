"""The planner as an HTTP service (FastAPI).

POST /v1/plan
    {"scene": <Scene>, "goal": {"point": [x, y]} | {"object": "<id>"[, "seat": n]} | {"path": [[x, y], ...]},
     "start": [x, y] (optional; default scene.character.position),
     "options": {"speed": 1.0, "accel": 0.8, "dt": 0.1, "cell_size": 0.05, "radius": 0.25, ...}}
    200: PlanResult JSON (start, goal, waypoints, trajectory {dt, times, positions, ...})
    422: {"detail": [{"loc": [...], "msg": "...", "type": "..."}]}   bad input
    409: {"detail": {"kind": "blocked_start"|"blocked_goal"|"no_path", "msg": "..."}}
    413: body too large
GET /healthz -> {"status": "ok", "numba": true}

`handle_plan(payload)` is the same handler without HTTP, used by
`planner.client.plan(..., url=None)`.
"""
from __future__ import annotations

import json
from typing import Annotated, Any

from fastapi import FastAPI, Request
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import JSONResponse
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from planner.errors import PlanningError
from planner.plan import PlanOptions, PlanResult, ScenePlanner
from services.errors import InputError
from services.schemas import ObjectId, Scene, SeatNumber, Vec2, field_errors_from_pydantic


def _num(lo: float, hi: float, *, gt: bool = False):
    if gt:
        return Annotated[float, Field(strict=True, allow_inf_nan=False, gt=lo, le=hi)]
    return Annotated[float, Field(strict=True, allow_inf_nan=False, ge=lo, le=hi)]


class GoalSpec(BaseModel):
    """Exactly one of: a point, an object (its seat's standing spot, or the nearest
    free point to it), or a path of waypoints to walk through in order."""

    model_config = ConfigDict(extra="forbid")
    point: Vec2 | None = None
    object: ObjectId | None = None
    path: Annotated[list[Vec2], Field(min_length=1, max_length=1024)] | None = None
    seat: SeatNumber | None = None  # with object: that seat's standing spot

    @model_validator(mode="after")
    def _exactly_one(self) -> "GoalSpec":
        if sum(v is not None for v in (self.point, self.object, self.path)) != 1:
            raise ValueError('goal needs exactly one of "point", "object" or "path"')
        if self.seat is not None and self.object is None:
            raise ValueError('goal "seat" needs "object"')
        return self


class PlanOptionsModel(BaseModel):
    model_config = ConfigDict(extra="forbid")
    speed: _num(0.0, 3.0, gt=True) = 1.0
    accel: _num(0.0, 5.0, gt=True) = 0.8
    dt: _num(0.01, 1.0) = 0.1
    cell_size: _num(0.02, 0.5) = 0.05
    radius: _num(0.0, 1.0) = 0.25
    z_min: _num(0.0, 3.0) = 0.05
    z_max: _num(0.0, 5.0) = 1.8
    margin: _num(0.0, 10.0) = 1.0
    snap_radius: _num(0.0, 2.0) = 0.5
    clearance_weight: _num(0.0, 10.0) = 1.5
    round_corners: bool = True
    stand_distance: _num(0.1, 2.0) = 0.55

    @model_validator(mode="after")
    def _band(self) -> "PlanOptionsModel":
        if not self.z_min < self.z_max:
            raise ValueError("z_min must be below z_max")
        return self


class PlanRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    scene: Scene
    goal: GoalSpec
    start: Vec2 | None = None
    options: PlanOptionsModel = Field(default_factory=PlanOptionsModel)


class RequestInvalid(Exception):
    """422: every problem with the request, as [{"loc", "msg", "type"}]."""

    def __init__(self, errors: list[dict]):
        super().__init__("; ".join(f"{'.'.join(map(str, e['loc']))}: {e['msg']}" for e in errors))
        self.errors = errors


def parse_request(payload: Any) -> PlanRequest:
    if isinstance(payload, PlanRequest):
        return payload
    try:
        return PlanRequest.model_validate(payload)
    except ValidationError as exc:
        raise RequestInvalid([e.as_dict() for e in field_errors_from_pydantic(exc)]) from None


def handle_plan(payload: Any) -> PlanResult:
    """Validate and plan. Raises RequestInvalid / InputError (422) or PlanningError (409)."""
    req = parse_request(payload)
    opts = PlanOptions.from_any(req.options)
    planner = ScenePlanner(req.scene, opts)
    start = list(req.start) if req.start is not None else None
    if req.goal.path is not None:
        return planner.plan_through([list(p) for p in req.goal.path], start, loc=["goal", "path"])
    goal: Any = ({"object": req.goal.object, "seat": req.goal.seat} if req.goal.object is not None
                 else {"point": list(req.goal.point)})
    return planner.plan(goal, start)


def _max_body() -> int:
    try:
        from services.config import get_settings

        return int(get_settings().max_body_bytes)
    except Exception:  # pragma: no cover
        return 25 * 1024 * 1024


def create_app() -> FastAPI:
    from planner.astar import HAVE_NUMBA

    app = FastAPI(title="InterScene planner", version="1")

    @app.get("/healthz")
    def healthz() -> dict:
        return {"status": "ok", "numba": HAVE_NUMBA}

    @app.post("/v1/plan")
    async def plan_endpoint(request: Request):
        limit = _max_body()
        declared = request.headers.get("content-length")
        if declared is not None and declared.isdigit() and int(declared) > limit:
            return JSONResponse(status_code=413, content={"detail": f"body larger than {limit} bytes"})
        body = await request.body()
        if len(body) > limit:
            return JSONResponse(status_code=413, content={"detail": f"body larger than {limit} bytes"})
        try:
            payload = json.loads(body, parse_constant=_reject_constant)
        except (ValueError, UnicodeDecodeError) as exc:
            return JSONResponse(status_code=422, content={"detail": [
                {"loc": ["body"], "msg": f"invalid JSON: {exc}", "type": "json_invalid"}]})
        if not isinstance(payload, dict):
            return JSONResponse(status_code=422, content={"detail": [
                {"loc": ["body"], "msg": "must be a JSON object", "type": "type_error"}]})
        try:
            result = await run_in_threadpool(handle_plan, payload)
        except RequestInvalid as exc:
            return JSONResponse(status_code=422, content={"detail": exc.errors})
        except InputError as exc:
            return JSONResponse(status_code=422, content={"detail": [exc.as_dict()]})
        except PlanningError as exc:
            return JSONResponse(status_code=409, content={"detail": exc.as_dict()})
        return JSONResponse(status_code=200, content=result.to_dict())

    return app


def _reject_constant(name: str) -> float:
    raise ValueError(f"{name} is not allowed")


_APP = None


def get_app():
    global _APP
    if _APP is None:
        _APP = create_app()
    return _APP


def __getattr__(name: str):  # `planner.service.app` for `uvicorn planner.service:app`
    if name == "app":
        return get_app()
    raise AttributeError(name)


def serve(host: str = "127.0.0.1", port: int = 8001) -> None:
    """Run the planner service with uvicorn (the `interscene planner` command)."""
    import uvicorn

    from planner.astar import warm_up

    warm_up()  # compile / load the search kernels before the first request
    uvicorn.run(get_app(), host=host, port=int(port), log_level="info")


__all__ = ["GoalSpec", "PlanOptionsModel", "PlanRequest", "RequestInvalid", "parse_request", "handle_plan",
           "create_app", "get_app", "serve"]

