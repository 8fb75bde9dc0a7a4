"""Process-wide settings, read once from the environment.

Every tunable that more than one component needs (limits enforced by the schemas,
queue timings, storage root) lives here so the API, the worker and the tests agree.
`get_settings()` is cached; tests that change the environment call
`reset_settings()` (or pass an explicit `Settings` where a function accepts one).
"""
from __future__ import annotations

import json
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


def _env_bool(name: str, default: bool) -> bool:
    value = os.environ.get(name)
    if value is None or value.strip() == "":
        return default
    v = value.strip().lower()
    if v in ("1", "true", "yes", "on"):
        return True
    if v in ("0", "false", "no", "off"):
        return False
    raise ValueError(f"environment variable {name} must be a boolean (1/0, true/false), got {value!r}")


def _env_mapping(name: str) -> tuple[tuple[str, str], ...]:
    """`KEY=VALUE,KEY2=VALUE2` (or a JSON object) as sorted (key, value) pairs."""
    value = os.environ.get(name, "").strip()
    if not value:
        return ()
    if value.startswith("{"):
        try:
            d = json.loads(value)
        except json.JSONDecodeError as exc:
            raise ValueError(f"environment variable {name} is not valid JSON: {exc}") from exc
        if not isinstance(d, dict):
            raise ValueError(f"environment variable {name} must be a JSON object")
        return tuple(sorted((str(k), str(v)) for k, v in d.items()))
    out = []
    for part in value.split(","):
        part = part.strip()
        if not part:
            continue
        k, sep, v = part.partition("=")
        if not sep or not k.strip():
            raise ValueError(f"environment variable {name}: expected KEY=VALUE pairs, got {part!r}")
        out.append((k.strip(), v.strip()))
    return tuple(sorted(out))


QUOTA_FIELDS = ("max_queued", "max_running", "sim_seconds_per_day")


def _env_quotas(name: str) -> tuple[tuple[str, tuple[tuple[str, float], ...]], ...]:
    """Per-key quota overrides: a JSON object {"<api key or client id>": {"max_queued": 10,
    "max_running": 2, "sim_seconds_per_day": 3600}, ...}; 0 means unlimited."""
    value = os.environ.get(name, "").strip()
    if not value:
        return ()
    try:
        d = json.loads(value)
    except json.JSONDecodeError as exc:
        raise ValueError(f"environment variable {name} is not valid JSON: {exc}") from exc
    if not isinstance(d, dict) or not all(isinstance(v, dict) for v in d.values()):
        raise ValueError(f"environment variable {name} must map keys to objects of limits")
    out = []
    for key, limits in d.items():
        bad = set(limits) - set(QUOTA_FIELDS)
        if bad:
            raise ValueError(f"environment variable {name}: unknown quota field(s) {sorted(bad)} "
                             f"(known: {', '.join(QUOTA_FIELDS)})")
        try:
            pairs = tuple(sorted((k, float(v)) for k, v in limits.items()))
        except (TypeError, ValueError) as exc:
            raise ValueError(f"environment variable {name}: limits must be numbers") from exc
        out.append((str(key), pairs))
    return tuple(sorted(out))


@dataclass(frozen=True)
class Settings:
    # --- connections and paths -------------------------------------------------
    redis_url: str = "redis://localhost:6379/0"
    storage_dir: str = "./data/results"
    mesh_dir: str = "./data/meshes"  # root for scene meshes given as {"path": ...}
    key_prefix: str = "interscene"  # every Redis key starts with this
    api_keys: tuple[str, ...] = field(default=(), repr=False)  # never printed
    api_keys_file: str = ""  # more keys, one per line; re-read on change (api.auth.KeyRing)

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
    cache_dir: str = "./data/cache"  # mesh hull cache (simulation.meshes); share it between workers of a host

    # --- batches ---------------------------------------------------------------
    max_batch_jobs: int = 1000  # jobs one POST /v1/batches may fan out to

    # --- result storage: S3-compatible object storage --------------------------
    # Used when s3_bucket is set (or storage_dir is "s3://bucket/prefix"); credentials
    # come from boto3's usual chain (AWS_ACCESS_KEY_ID, AWS_SECRET_ACCESS_KEY, ...).
    s3_bucket: str = ""
    s3_prefix: str = ""
    s3_endpoint_url: str = ""  # e.g. a MinIO / Ceph endpoint; empty = AWS
    s3_region: str = ""
    s3_presign: bool = False  # clip downloads redirect (307) to a presigned URL
    s3_presign_ttl_s: int = 3600

    # --- webhooks ----------------------------------------------------------------
    webhook_secrets: tuple[tuple[str, str], ...] = field(default=(), repr=False)  # api key -> secret
    webhook_secret: str = field(default="", repr=False)  # master secret: per-key secrets derived from it
    webhook_max_attempts: int = 8
    webhook_backoff_s: float = 2.0  # first retry after this, doubling each time
    webhook_backoff_max_s: float = 600.0
    webhook_timeout_s: float = 10.0  # per POST
    webhook_poll_s: float = 0.5  # how often a sender looks for due deliveries
    webhook_lease_s: float = 60.0  # a claimed delivery whose sender vanished is retried after this
    webhooks_in_worker: bool = True  # every worker runs a sender thread
    callback_allow_private: bool = True  # loopback/private/link-local callback hosts allowed (local use)
    callback_allowed_hosts: tuple[str, ...] = ()  # non-empty: only these hosts (or *.suffix) allowed
    max_callback_url_len: int = 2048

    # --- quotas per API key (0 = unlimited) ------------------------------------
    quota_max_queued: int = 100_000  # jobs waiting in the queue
    quota_max_running: int = 0  # jobs running at once
    quota_sim_seconds_per_day: float = 1_000_000.0  # simulated seconds per UTC day
    quota_overrides: tuple = ()  # ((key or client id, ((field, value), ...)), ...)
    quota_retry_after_s: int = 10  # Retry-After for a full queue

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
            api_keys_file=_env_str("INTERSCENE_API_KEYS_FILE", d.api_keys_file),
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
            cache_dir=_env_str("INTERSCENE_CACHE_DIR", d.cache_dir),
            max_batch_jobs=_env_int("INTERSCENE_MAX_BATCH_JOBS", d.max_batch_jobs),
            s3_bucket=_env_str("INTERSCENE_S3_BUCKET", d.s3_bucket),
            s3_prefix=_env_str("INTERSCENE_S3_PREFIX", d.s3_prefix),
            s3_endpoint_url=_env_str("INTERSCENE_S3_ENDPOINT_URL", d.s3_endpoint_url),
            s3_region=_env_str("INTERSCENE_S3_REGION", d.s3_region),
            s3_presign=_env_bool("INTERSCENE_S3_PRESIGN", d.s3_presign),
            s3_presign_ttl_s=_env_int("INTERSCENE_S3_PRESIGN_TTL_S", d.s3_presign_ttl_s),
            webhook_secrets=_env_mapping("INTERSCENE_WEBHOOK_SECRETS"),
            webhook_secret=_env_str("INTERSCENE_WEBHOOK_SECRET", d.webhook_secret),
            webhook_max_attempts=_env_int("INTERSCENE_WEBHOOK_MAX_ATTEMPTS", d.webhook_max_attempts),
            webhook_backoff_s=_env_float("INTERSCENE_WEBHOOK_BACKOFF_S", d.webhook_backoff_s),
            webhook_backoff_max_s=_env_float("INTERSCENE_WEBHOOK_BACKOFF_MAX_S", d.webhook_backoff_max_s),
            webhook_timeout_s=_env_float("INTERSCENE_WEBHOOK_TIMEOUT_S", d.webhook_timeout_s),
            webhook_poll_s=_env_float("INTERSCENE_WEBHOOK_POLL_S", d.webhook_poll_s),
            webhook_lease_s=_env_float("INTERSCENE_WEBHOOK_LEASE_S", d.webhook_lease_s),
            webhooks_in_worker=_env_bool("INTERSCENE_WEBHOOKS_IN_WORKER", d.webhooks_in_worker),
            callback_allow_private=_env_bool("INTERSCENE_CALLBACK_ALLOW_PRIVATE", d.callback_allow_private),
            callback_allowed_hosts=_env_list("INTERSCENE_CALLBACK_ALLOWED_HOSTS"),
            max_callback_url_len=_env_int("INTERSCENE_MAX_CALLBACK_URL_LEN", d.max_callback_url_len),
            quota_max_queued=_env_int("INTERSCENE_QUOTA_MAX_QUEUED", d.quota_max_queued),
            quota_max_running=_env_int("INTERSCENE_QUOTA_MAX_RUNNING", d.quota_max_running),
            quota_sim_seconds_per_day=_env_float("INTERSCENE_QUOTA_SIM_SECONDS_PER_DAY",
                                                 d.quota_sim_seconds_per_day),
            quota_overrides=_env_quotas("INTERSCENE_QUOTAS"),
            quota_retry_after_s=_env_int("INTERSCENE_QUOTA_RETRY_AFTER_S", d.quota_retry_after_s),
        )


# What each Settings field means, for the README's configuration reference
# (`python docs/settings_table.py` prints it; tests/test_docs.py checks that every
# field has a line here and that the README holds the printed table).
FIELD_HELP: dict[str, str] = {
    "redis_url": "Redis connection URL of the queue, job records and quota accounting.",
    "storage_dir": "Result storage: a local directory, or `s3://bucket/prefix` for S3-compatible storage.",
    "mesh_dir": "Root of scene meshes given as `{\"path\": ...}` (`INTERSCENE_MESH_ROOT` overrides it).",
    "key_prefix": "Prefix of every Redis key.",
    "api_keys": "Comma-separated API keys; empty (and no keys file) = no authentication. Never printed.",
    "api_keys_file": "File of more API keys (one per line or comma-separated, `#` comments); "
                     "re-read when it changes, so keys rotate without a restart.",
    "max_objects": "Most objects in one scene.",
    "max_actions": "Most actions in one instruction.",
    "max_path_points": "Most points of one `follow` path.",
    "max_mesh_b64_bytes": "Largest base64 text of one embedded mesh, bytes (16 MiB).",
    "max_total_mesh_b64_bytes": "Largest base64 text of all the meshes of one scene, bytes (20 MiB).",
    "max_metadata_bytes": "Largest caller `metadata` of a job, as JSON, bytes.",
    "max_body_bytes": "Largest HTTP request body, bytes (25 MiB); larger bodies get 413 without being read.",
    "max_sim_seconds": "Upper bound of a job's `options.max_seconds` (simulated seconds).",
    "max_coord": "Largest |x|, |y|, |z| of any position, metres.",
    "max_attempts": "Deliveries of one job before it is failed.",
    "claim_min_idle_ms": "A queue entry idle this long (its worker died) is taken over by another worker, ms.",
    "heartbeat_s": "How often a worker renews its claim on the job it runs, s.",
    "block_ms": "XREADGROUP block time; also how often a worker checks for entries to take over, ms.",
    "job_wall_clock_s": "Wall-clock limit of one job in the worker, s.",
    "job_kill_grace_s": "After the wall-clock limit, time the pipeline gets to stop before SIGALRM, s.",
    "finished_ttl_s": "How long job records and results are kept after a job finishes, s (7 days).",
    "idempotency_ttl_s": "How long an `Idempotency-Key` is remembered, s (1 day).",
    "list_max_jobs": "Jobs kept in the job listing index.",
    "pipeline": "`module:function` the worker calls for each job.",
    "cache_dir": "Mesh convex-hull cache directory; share it between the workers of a host "
                 "(`interscene worker` makes it absolute and sets the variable, which simulation.meshes reads).",
    "max_batch_jobs": "Most jobs one `POST /v1/batches` may fan out to.",
    "s3_bucket": "S3 bucket for results (S3 storage is used when this is set).",
    "s3_prefix": "Key prefix inside the S3 bucket.",
    "s3_endpoint_url": "S3 endpoint, e.g. MinIO or Ceph; empty = AWS. Credentials come from boto3's usual chain.",
    "s3_region": "S3 region; empty = boto3's default.",
    "s3_presign": "Clip downloads redirect (307) to a presigned S3 URL instead of streaming through the API.",
    "s3_presign_ttl_s": "Lifetime of a presigned URL, s.",
    "webhook_secrets": "Webhook signing secrets per API key (or client id, or `*`): `KEY=SECRET,...` "
                       "or a JSON object. Never printed.",
    "webhook_secret": "Master secret: per-key webhook secrets are derived from it. Never printed.",
    "webhook_max_attempts": "POSTs of one webhook delivery before it is given up.",
    "webhook_backoff_s": "First webhook retry after this, doubling each time, s.",
    "webhook_backoff_max_s": "Longest wait between webhook retries, s.",
    "webhook_timeout_s": "Timeout of one webhook POST, s.",
    "webhook_poll_s": "How often a webhook sender looks for due deliveries, s.",
    "webhook_lease_s": "A claimed delivery whose sender vanished is retried after this, s.",
    "webhooks_in_worker": "Every worker runs a webhook sender thread (else run `interscene webhooks`).",
    "callback_allow_private": "Callback URLs may point at loopback, private or link-local hosts (local use).",
    "callback_allowed_hosts": "Comma-separated hosts (or `*.suffix`); non-empty: only these callback hosts.",
    "max_callback_url_len": "Longest callback URL, characters.",
    "quota_max_queued": "Per API key: most jobs waiting in the queue (0 = unlimited).",
    "quota_max_running": "Per API key: most jobs running at once (0 = unlimited).",
    "quota_sim_seconds_per_day": "Per API key: simulated seconds per UTC day (0 = unlimited).",
    "quota_overrides": "Per-key quota overrides, JSON: `{\"<api key or client id or *>\": "
                       "{\"max_queued\": 10, \"max_running\": 2, \"sim_seconds_per_day\": 3600}}`.",
    "quota_retry_after_s": "`Retry-After` of a 429 for a full queue, s.",
}


@lru_cache(maxsize=1)
def get_settings() -> Settings:
    return Settings.from_env()


def reset_settings() -> None:
    """Forget the cached settings (tests that change the environment call this)."""
    get_settings.cache_clear()
