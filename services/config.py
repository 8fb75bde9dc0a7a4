"""Process-wide settings, read once from the environment.

Every tunable that more than one component needs (limits enforced by the schemas,
queue timings, storage root) lives here so the API, the worker and the tests agree.
`get_settings()` is cached; tests that change the environment call
`reset_settings()` (or pass an explicit `Settings` where a function accepts one).
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field, replace
from functools import lru_cache


def _env_str(name: str, default: str) -> str:
    value = os.environ.get(name)
    return default if value is None or value.strip() == "" else value.strip()


def _env_int(name: str, default: int) -> int:
    value = os.environ.get(name)
    if value is None or value.strip() == "":
        return default
    try:
        return int(value)
    except ValueError as exc:  # a clear message beats a traceback deep in startup
        raise ValueError(f"environment variable {name} must be an integer, got {value!r}") from exc


def _env_float(name: str, default: float) -> float:
    value = os.environ.get(name)
    if value is None or value.strip() == "":
        return default
    try:
        return float(value)
    except ValueError as exc:
        raise ValueError(f"environment variable {name} must be a number, got {value!r}") from exc


def _env_list(name: str) -> tuple[str, ...]:
    value = os.environ.get(name, "")
    return tuple(part.strip() for part in value.split(",") if part.strip())


@dataclass(frozen=True)
class Settings:
    # --- connections and paths -------------------------------------------------
    redis_url: str = "redis://localhost:6379/0"
    storage_dir: str = "./data/results"
    mesh_dir: str = "./data/meshes"  # root for scene meshes given as {"path": ...}
    key_prefix: str = "interscene"  # every Redis key starts with this
    api_keys: tuple[str, ...] = field(default=(), repr=False)  # never printed

    # --- input limits (enforced by services.schemas) ---------------------------
    max_objects: int = 64
    max_actions: int = 32
    max_path_points: int = 1024
    max_mesh_b64_bytes: int = 16 * 1024 * 1024  # one mesh's base64 text
    max_total_mesh_b64_bytes: int = 20 * 1024 * 1024  # all meshes of a scene
    max_metadata_bytes: int = 16 * 1024  # JobRequest.metadata as JSON
    max_body_bytes: int = 25 * 1024 * 1024  # HTTP request body
    max_sim_seconds: float = 600.0  # upper bound for JobOptions.max_seconds
    max_coord: float = 1000.0  # |x|, |y|, |z| of any position, metres

    # --- queue -----------------------------------------------------------------
    max_attempts: int = 3  # deliveries of one job before it is failed
    claim_min_idle_ms: int = 20_000  # an entry idle this long is reclaimed
    heartbeat_s: float = 5.0  # worker re-claims its own entry this often
    block_ms: int = 2_000  # XREADGROUP block time (also the reclaim check period)
    job_wall_clock_s: float = 900.0  # per-job wall-clock limit in the worker
    job_kill_grace_s: float = 30.0  # then SIGALRM if the pipeline ignores should_cancel
    finished_ttl_s: int = 7 * 24 * 3600  # job records/results after they finish
    idempotency_ttl_s: int = 24 * 3600
    list_max_jobs: int = 10_000  # jobs kept in the listing index
    pipeline: str = "worker.pipeline:run_job"  # module:function the worker calls

    def with_overrides(self, **kwargs) -> "Settings":
        return replace(self, **kwargs)

    @classmethod
    def from_env(cls) -> "Settings":
        d = cls()
        return cls(
            redis_url=_env_str("REDIS_URL", d.redis_url),
            storage_dir=_env_str("INTERSCENE_STORAGE_DIR", d.storage_dir),
            mesh_dir=_env_str("INTERSCENE_MESH_DIR", d.mesh_dir),
            key_prefix=_env_str("INTERSCENE_KEY_PREFIX", d.key_prefix),
            api_keys=_env_list("INTERSCENE_API_KEYS"),
            max_objects=_env_int("INTERSCENE_MAX_OBJECTS", d.max_objects),
            max_actions=_env_int("INTERSCENE_MAX_ACTIONS", d.max_actions),
            max_path_points=_env_int("INTERSCENE_MAX_PATH_POINTS", d.max_path_points),
            max_mesh_b64_bytes=_env_int("INTERSCENE_MAX_MESH_B64_BYTES", d.max_mesh_b64_bytes),
            max_total_mesh_b64_bytes=_env_int(
                "INTERSCENE_MAX_TOTAL_MESH_B64_BYTES", d.max_total_mesh_b64_bytes),
            max_metadata_bytes=_env_int("INTERSCENE_MAX_METADATA_BYTES", d.max_metadata_bytes),
            max_body_bytes=_env_int("INTERSCENE_MAX_BODY_BYTES", d.max_body_bytes),
            max_sim_seconds=_env_float("INTERSCENE_MAX_SIM_SECONDS", d.max_sim_seconds),
            max_coord=_env_float("INTERSCENE_MAX_COORD", d.max_coord),
            max_attempts=_env_int("INTERSCENE_MAX_ATTEMPTS", d.max_attempts),
            claim_min_idle_ms=_env_int("INTERSCENE_CLAIM_MIN_IDLE_MS", d.claim_min_idle_ms),
            heartbeat_s=_env_float("INTERSCENE_HEARTBEAT_S", d.heartbeat_s),
            block_ms=_env_int("INTERSCENE_BLOCK_MS", d.block_ms),
            job_wall_clock_s=_env_float("INTERSCENE_JOB_WALL_CLOCK_S", d.job_wall_clock_s),
            job_kill_grace_s=_env_float("INTERSCENE_JOB_KILL_GRACE_S", d.job_kill_grace_s),
            finished_ttl_s=_env_int("INTERSCENE_FINISHED_TTL_S", d.finished_ttl_s),
            idempotency_ttl_s=_env_int("INTERSCENE_IDEMPOTENCY_TTL_S", d.idempotency_ttl_s),
            list_max_jobs=_env_int("INTERSCENE_LIST_MAX_JOBS", d.list_max_jobs),
            pipeline=_env_str("INTERSCENE_PIPELINE", d.pipeline),
        )


@lru_cache(maxsize=1)
def get_settings() -> Settings:
    return Settings.from_env()


def reset_settings() -> None:
    """Forget the cached settings (tests that change the environment call this)."""
    get_settings.cache_clear()
