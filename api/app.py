"""The REST API application.

    create_app(settings=None) -> FastAPI
    serve(host, port)          # `interscene serve`

Error bodies are always JSON: 422 `{"detail": [{"loc": [...], "msg": "..."}]}` for
bad input (schema errors, cross-field checks, services.errors.InputError),
`{"detail": "..."}` otherwise. Redis trouble is a 503, anything unexpected a plain
500 without internals.
"""
from __future__ import annotations

import gc
import logging
import os
from contextlib import asynccontextmanager

import redis
from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.openapi.utils import get_openapi
from fastapi.responses import JSONResponse

from api import service
from api.auth import KeyRing
from api.conversion import ClipConverter
from api.metrics import make_registry
from api.middleware import BodySizeLimit, RequestMetrics
from api.routes import OPENAPI_MODELS, REF, api, ops
from services.config import Settings, get_settings
from services.errors import InputError
from services.queue import AsyncJobQueue, IdempotencyConflict, JobQueue
from services.schemas import SceneValidationError
from services.storage import get_storage

log = logging.getLogger("interscene.api")


def _validation_detail(exc: RequestValidationError) -> list[dict]:
    out = []
    for e in exc.errors():
        out.append({"loc": list(e.get("loc", ())), "msg": e.get("msg", "invalid value"),
                    "type": e.get("type", "value_error")})
    return out


def _install_handlers(app: FastAPI) -> None:
    @app.exception_handler(SceneValidationError)
    async def _scene_invalid(request: Request, exc: SceneValidationError):
        return JSONResponse({"detail": exc.as_list()}, status_code=422)

    @app.exception_handler(InputError)
    async def _input_error(request: Request, exc: InputError):
        return JSONResponse({"detail": service.input_error_detail(exc)}, status_code=422)

    @app.exception_handler(RequestValidationError)
    async def _request_invalid(request: Request, exc: RequestValidationError):
        return JSONResponse({"detail": _validation_detail(exc)}, status_code=422)

    @app.exception_handler(service.NotFound)
    async def _not_found(request: Request, exc: service.NotFound):
        return JSONResponse({"detail": str(exc)}, status_code=404)

    @app.exception_handler(service.Conflict)
    async def _conflict(request: Request, exc: service.Conflict):
        return JSONResponse({"detail": str(exc)}, status_code=409)

    @app.exception_handler(IdempotencyConflict)
    async def _idem(request: Request, exc: IdempotencyConflict):
        return JSONResponse({"detail": str(exc)}, status_code=409)

    @app.exception_handler(redis.RedisError)
    async def _redis_down(request: Request, exc: redis.RedisError):
        log.warning("redis error on %s %s: %s", request.method, request.url.path, exc)
        return JSONResponse({"detail": "the job store is unavailable; try again shortly"},
                            status_code=503, headers={"Retry-After": "5"})

    @app.exception_handler(Exception)
    async def _unexpected(request: Request, exc: Exception):
        log.exception("unhandled error on %s %s", request.method, request.url.path)
        return JSONResponse({"detail": "internal server error"}, status_code=500)


def warm_up() -> None:
    """Validate a tiny job once so lazy imports (furniture defaults) happen at
    start-up, not in the first request."""
    try:
        from services.schemas import parse_job_request

        parse_job_request({"scene": {"objects": [{"id": "c", "kind": "chair", "pose": {"position": [2, 0, 0]}}],
                                     "character": {"position": [0, 0]}},
                           "instruction": {"actions": [{"do": "idle", "seconds": 1}]}})
    except Exception as exc:  # never block start-up on this
        log.warning("warm-up validation failed: %s", exc)


def create_app(settings: Settings | None = None) -> FastAPI:
    settings = settings or get_settings()
    queue = JobQueue(settings=settings)  # sync client: /metrics scrapes (threadpool)
    aqueue = AsyncJobQueue(settings=settings)  # request handlers
    storage = get_storage(settings)
    registry, latency = make_registry(queue)
    converter = ClipConverter(settings)
    warm_up()

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        try:
            await aqueue.ensure_group()
        except redis.RedisError as exc:  # /readyz reports it; do not crash-loop
            log.warning("redis not reachable at startup: %s", exc)
        # Take what startup loaded (numpy, MuJoCo, the schemas, the app) out of the
        # collector's generations: full collections over that heap stalled the event
        # loop for tens of ms, the submits' p99 (bench/bench_api.py: 48 -> 6 ms).
        gc.collect()
        gc.freeze()
        yield
        converter.close()
        await aqueue.close()
        queue.close()

    app = FastAPI(title="InterScene", version="0.1.0", lifespan=lifespan,
                  description="Motion synthesis for a physically simulated humanoid in 3D indoor scenes.")
    app.state.settings = settings
    app.state.keyring = KeyRing(settings.api_keys, settings.api_keys_file)
    app.state.queue = queue
    app.state.aqueue = aqueue
    app.state.storage = storage
    app.state.converter = converter
    app.state.registry = registry
    app.include_router(api)
    app.include_router(ops)
    from api.preview import router as preview_router  # the web preview and its endpoints
    app.include_router(preview_router)
    _install_handlers(app)
    # Outermost first: metrics see every request, including 413s.
    app.add_middleware(BodySizeLimit, limit=settings.max_body_bytes)
    app.add_middleware(RequestMetrics, histogram=latency)

    def openapi():
        if app.openapi_schema:
            return app.openapi_schema
        schema = get_openapi(title=app.title, version=app.version, description=app.description,
                             routes=app.routes)
        comps = schema.setdefault("components", {}).setdefault("schemas", {})
        for model in OPENAPI_MODELS:
            s = model.model_json_schema(ref_template=REF)
            for name, sub in s.pop("$defs", {}).items():
                comps.setdefault(name, sub)
            comps.setdefault(model.__name__, s)
        app.openapi_schema = schema
        return schema

    app.openapi = openapi
    from api.batches import install as install_pipeline_routes  # batches, usage, webhooks; 429 on quotas
    install_pipeline_routes(app)
    return app


def serve(host: str = "127.0.0.1", port: int = 8000) -> None:
    """Run the API on uvicorn. INTERSCENE_API_WORKERS processes (default 1);
    INTERSCENE_ACCESS_LOG=0 turns the access log off."""
    import uvicorn

    workers = int(os.environ.get("INTERSCENE_API_WORKERS", "1"))
    access_log = os.environ.get("INTERSCENE_ACCESS_LOG", "1") not in ("0", "false", "no")
    logging.basicConfig(level=os.environ.get("INTERSCENE_LOG_LEVEL", "INFO"),
                        format="%(asctime)s %(levelname)s %(name)s: %(message)s")
    uvicorn.run("api.app:create_app", factory=True, host=host, port=port, workers=workers,
                access_log=access_log, log_level=os.environ.get("INTERSCENE_LOG_LEVEL", "info").lower(),
                proxy_headers=False)
