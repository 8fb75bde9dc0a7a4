"""Trained controllers: ONNX policies listed in models/manifest.json, run with
onnxruntime on the CPU.

`PolicySet.load(models_dir)` reads the manifest and opens one InferenceSession per
policy (CPU provider, one intra-op thread), once per process and manifest version.
Every entry is checked against the code that will feed and read it: the observation
size and layout must be what simulation.observations builds for that task, the action
mapping and joint order what simulation.humanoid uses, the timing the worker's
stepping, and the file's sha256 the recorded one. Any mismatch is a `PolicyError`
naming the policy and the field.

`policy.act(obs (n, obs_dim) float32) -> (n, 28) float32` returns actions in [-1, 1].
"""
from __future__ import annotations

import hashlib
import json
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from simulation import humanoid as H
from simulation import observations as O

DEFAULT_MODELS_DIR = Path(__file__).resolve().parent.parent / "models"
MANIFEST_NAME = "manifest.json"

# What the code builds for each task's goal: (layout name, dims).
TASK_GOALS: dict[str, tuple[str, int]] = {
    "follow": ("follow_goal", O.FOLLOW_GOAL_DIM),
    "sit": ("object_goal", O.OBJECT_GOAL_DIM),
    "getup": ("object_goal", O.OBJECT_GOAL_DIM),
}
ACTION_TOL = 1e-5  # the manifest rounds the action mapping to 6 decimals


class PolicyError(RuntimeError):
    """A policy is missing or does not fit the code; `policy` and `field` say which."""

    def __init__(self, msg: str, policy: str | None = None, field: str | None = None):
        super().__init__(msg)
        self.policy = policy
        self.field = field


def expected_layout(task: str) -> list[dict]:
    goal_name, goal_dim = TASK_GOALS[task]
    return [{"name": "character_state", "dim": O.CHARACTER_STATE_DIM}, {"name": goal_name, "dim": goal_dim}]


def expected_obs_dim(task: str) -> int:
    return O.CHARACTER_STATE_DIM + TASK_GOALS[task][1]


def manifest_entry(task: str, path: Path, info: dict | None = None) -> dict:
    """The manifest entry of the policy file at `path`, from the code's own tables
    (what validate_entry will hold it to), plus `info` (training figures, notes)."""
    return {
        "file": path.name,
        "sha256": _sha256(path),
        "obs_dim": expected_obs_dim(task),
        "observation_layout": expected_layout(task),
        "action_dim": H.NUM_DOF,
        "action_offset": [round(float(v), 6) for v in H.ACTION_OFFSET],
        "action_scale": [round(float(v), 6) for v in H.ACTION_SCALE],
        "joint_names": list(H.JOINT_NAMES),
        "control_dt": H.CONTROL_DT,
        "physics_dt": H.PHYSICS_DT,
        "exported_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        **(info or {}),
    }


def register_policy(task: str, path: Path, info: dict | None = None) -> dict:
    """Add or replace `task`'s entry in the manifest beside `path` (atomic rewrite)."""
    manifest_path = path.parent / MANIFEST_NAME
    manifest = (json.loads(manifest_path.read_text()) if manifest_path.exists()
                else {"version": 1, "policies": {}})
    entry = manifest_entry(task, path, info)
    manifest["policies"][task] = entry
    tmp = manifest_path.with_name("." + MANIFEST_NAME + ".tmp")
    tmp.write_text(json.dumps(manifest, indent=2) + "\n")
    tmp.replace(manifest_path)
    return entry


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def validate_entry(task: str, entry: dict, models_dir: Path, manifest_label: str = "models/manifest.json",
                   check_file: bool = True) -> Path:
    """Check one manifest entry against the code; returns the ONNX file's path.
    Raises PolicyError(policy=task, field=...) on the first mismatch."""

    def bad(field: str, why: str) -> PolicyError:
        return PolicyError(f"{task} policy in {manifest_label}: field {field!r} {why}", task, field)

    if not isinstance(entry, dict):
        raise bad("policies", "entry is not an object")
    if task not in TASK_GOALS:
        raise bad("policies", f"names an unknown task (known: {', '.join(TASK_GOALS)})")
    for name in ("file", "sha256", "obs_dim", "observation_layout", "action_dim", "action_offset",
                 "action_scale", "joint_names"):
        if name not in entry:
            raise bad(name, "is missing")
    want_dim = expected_obs_dim(task)
    if entry["obs_dim"] != want_dim:
        raise bad("obs_dim", f"is {entry['obs_dim']!r} but the code builds a {want_dim}-D observation "
                             f"for {task} (character_state {O.CHARACTER_STATE_DIM} + "
                             f"{TASK_GOALS[task][0]} {TASK_GOALS[task][1]})")
    want_layout = expected_layout(task)
    layout = entry["observation_layout"]
    norm = None
    if isinstance(layout, list):
        try:
            norm = [{"name": str(x["name"]), "dim": int(x["dim"])} for x in layout]
        except (TypeError, KeyError, ValueError):
            norm = None
    if norm != want_layout:
        raise bad("observation_layout", f"is {layout!r} but the code builds {want_layout!r}")
    if entry["action_dim"] != H.NUM_DOF:
        raise bad("action_dim", f"is {entry['action_dim']!r} but the character has {H.NUM_DOF} actuators")
    for name, want in (("action_offset", H.ACTION_OFFSET), ("action_scale", H.ACTION_SCALE)):
        try:
            got = np.asarray(entry[name], dtype=float)
        except (TypeError, ValueError):
            raise bad(name, "is not a list of numbers") from None
        if got.shape != want.shape:
            raise bad(name, f"has {got.size} values; simulation.humanoid has {want.size}")
        diff = np.abs(got - want)
        if not np.all(diff <= ACTION_TOL):
            j = int(np.flatnonzero(diff > ACTION_TOL)[0])
            raise bad(name, f"differs from simulation.humanoid at {H.JOINT_NAMES[j]} "
                            f"({got[j]:.6g} vs {want[j]:.6g})")
    if list(entry["joint_names"]) != list(H.JOINT_NAMES):
        got = list(entry["joint_names"])
        k = next((i for i, (a, b) in enumerate(zip(got, H.JOINT_NAMES)) if a != b), min(len(got), H.NUM_DOF))
        raise bad("joint_names", f"differs from simulation.humanoid.JOINT_NAMES at index {k}")
    for name, want in (("control_dt", H.CONTROL_DT), ("physics_dt", H.PHYSICS_DT)):
        if name in entry and abs(float(entry[name]) - want) > 1e-9:
            raise bad(name, f"is {entry[name]!r} but the worker steps with {want!r}")
    fname = entry["file"]
    if not isinstance(fname, str) or "/" in fname or "\\" in fname or fname.startswith("."):
        raise bad("file", f"must be a file name in the models directory, got {fname!r}")
    path = models_dir / fname
    if check_file:
        if not path.is_file():
            raise bad("file", f"names {fname!r}, which is not in {models_dir}")
        digest = _sha256(path)
        if digest != entry["sha256"]:
            raise bad("sha256", f"does not match {fname} (file hashes to {digest[:12]}..., "
                                f"manifest says {str(entry['sha256'])[:12]}...)")
    return path


class Policy:
    """One ONNX policy."""

    def __init__(self, task: str, path: Path, entry: dict, session):
        self.task = task
        self.path = path
        self.entry = entry
        self.session = session
        self.obs_dim = int(entry["obs_dim"])
        self.action_dim = int(entry["action_dim"])
        inputs = session.get_inputs()
        outputs = session.get_outputs()
        if len(inputs) != 1 or len(outputs) < 1:
            raise PolicyError(f"{task} policy {path.name}: expected one input and an action output", task, "file")
        self.input_name = inputs[0].name
        self.output_names = [outputs[0].name]
        shape = inputs[0].shape
        if len(shape) != 2 or (isinstance(shape[1], int) and shape[1] != self.obs_dim):
            raise PolicyError(f"{task} policy {path.name}: the graph takes input {shape}, manifest obs_dim is "
                              f"{self.obs_dim}", task, "obs_dim")
        oshape = outputs[0].shape
        if len(oshape) != 2 or (isinstance(oshape[1], int) and oshape[1] != self.action_dim):
            raise PolicyError(f"{task} policy {path.name}: the graph returns {oshape}, manifest action_dim is "
                              f"{self.action_dim}", task, "action_dim")
        self._feed: dict[str, np.ndarray] = {}
        self._run = session.run
        self._one_obs, self._one_run, self._one_action = self.one_row_runner()
        self._one_lock = threading.Lock()

    def one_row_runner(self):
        """(obs buffer (1, obs_dim), run(), action buffer (1, action_dim)), float32: write
        the observation into the first buffer, call run(), read the second. The
        buffers are bound to the session once (OrtValues sharing their memory), so a
        call costs about a third of a plain session.run: the worker runs one row per
        control step. One runner per thread."""
        import onnxruntime as ort

        obs = np.zeros((1, self.obs_dim), np.float32)
        action = np.zeros((1, self.action_dim), np.float32)
        binding = self.session.io_binding()
        binding.bind_ortvalue_input(self.input_name, ort.OrtValue.ortvalue_from_numpy(obs))
        binding.bind_ortvalue_output(self.output_names[0], ort.OrtValue.ortvalue_from_numpy(action))
        run_with = self.session.run_with_iobinding
        return obs, (lambda: run_with(binding)), action

    @property
    def iteration(self) -> Any:
        return self.entry.get("iteration")

    def act(self, obs: np.ndarray) -> np.ndarray:
        """Actions (n, 28) in [-1, 1] for observations (n, obs_dim) float32."""
        if obs.ndim == 2 and obs.shape == self._one_obs.shape:
            with self._one_lock:
                self._one_obs[:] = obs
                self._one_run()
                return self._one_action.copy()
        if obs.dtype != np.float32:
            obs = obs.astype(np.float32)
        self._feed[self.input_name] = obs
        return self._run(self.output_names, self._feed)[0]

    def __call__(self, obs: np.ndarray) -> np.ndarray:
        """Actions as float64 for observations of any float dtype (the evals' use)."""
        return self.act(np.asarray(obs, dtype=np.float32)).astype(np.float64)

    def describe(self) -> dict:
        return {"file": self.path.name, "sha256": self.entry.get("sha256"), "iteration": self.entry.get("iteration"),
                "env_steps": self.entry.get("env_steps")}


def _label(d: Path) -> str:
    """How messages name the manifest: relative to the repository when inside it
    ("models/manifest.json"), else its absolute path."""
    try:
        return str((d / MANIFEST_NAME).relative_to(DEFAULT_MODELS_DIR.parent))
    except ValueError:
        return str(d / MANIFEST_NAME)


def _session(path: Path, threads: int = 1):
    import onnxruntime as ort

    so = ort.SessionOptions()
    so.intra_op_num_threads = threads
    so.inter_op_num_threads = 1
    so.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    so.log_severity_level = 3
    return ort.InferenceSession(str(path), sess_options=so, providers=["CPUExecutionProvider"])


@dataclass
class PolicySet:
    models_dir: Path
    policies: dict[str, Policy]
    manifest: dict
    manifest_label: str = "models/manifest.json"

    def __contains__(self, task: str) -> bool:
        return task in self.policies

    def get(self, task: str) -> Policy:
        p = self.policies.get(task)
        if p is None:
            raise PolicyError(f"no {task} policy in {self.manifest_label}", task, "policies")
        return p

    def describe(self) -> dict:
        return {k: p.describe() for k, p in self.policies.items()}

    @classmethod
    def load(cls, models_dir: str | Path = "models", *, use_cache: bool = True, retries: int = 2,
             retry_wait: float = 0.5) -> "PolicySet":
        """Load and validate every policy of `models_dir/manifest.json`.

        A relative `models_dir` that does not exist from the working directory is taken
        relative to the repository. Sessions are cached per process until the manifest
        changes. The training run rewrites the manifest in place, so a read that finds
        it half-written or out of step with its files is retried `retries` times."""
        d = Path(models_dir)
        if not d.is_absolute() and not d.exists() and (DEFAULT_MODELS_DIR.parent / d).exists():
            d = DEFAULT_MODELS_DIR.parent / d
        d = d.resolve()
        label = _label(d)
        mpath = d / MANIFEST_NAME
        attempt = 0
        while True:
            try:
                return cls._load_once(d, mpath, label, use_cache)
            except PolicyError as exc:
                transient = exc.field in ("sha256", "manifest")
                if not transient or attempt >= retries:
                    raise
            attempt += 1
            time.sleep(retry_wait)

    @classmethod
    def _load_once(cls, d: Path, mpath: Path, label: str, use_cache: bool) -> "PolicySet":
        if not mpath.is_file():
            return cls(d, {}, {"version": 1, "policies": {}}, label)
        st = mpath.stat()
        key = (str(d), st.st_mtime_ns, st.st_size)
        if use_cache:
            with _LOCK:
                hit = _SETS.get(str(d))
                if hit is not None and hit[0] == key:
                    return hit[1]
        text = mpath.read_text()
        try:
            manifest = json.loads(text)
        except json.JSONDecodeError as exc:
            raise PolicyError(f"{label} is not valid JSON ({exc})", None, "manifest") from None
        pol = manifest.get("policies") if isinstance(manifest, dict) else None
        if not isinstance(pol, dict):
            raise PolicyError(f"{label} has no 'policies' object", None, "policies")
        policies = {}
        for task, entry in pol.items():
            path = validate_entry(task, entry, d, label)
            policies[task] = Policy(task, path, entry, _session(path))
        ps = cls(d, policies, manifest, label)
        if use_cache:
            with _LOCK:
                _SETS[str(d)] = (key, ps)
        return ps


def open_policy(task: str, path: str | Path, *, threads: int = 1) -> Policy:
    """One ONNX file as a `Policy`, held to the service's checks: the entry of the
    manifest beside it when that lists this file for `task` (sha256 included), else
    the code's own entry for `task` (a checkpoint exported for one eval), so the
    graph's input and output sizes are checked either way. The evals and analysis
    scripts open policies here, the worker through `PolicySet`."""
    path = Path(path).resolve()
    if not path.is_file():
        raise PolicyError(f"{task} policy: no file {path}", task, "file")
    manifest_path = path.parent / MANIFEST_NAME
    entry = None
    if manifest_path.is_file():
        listed = json.loads(manifest_path.read_text()).get("policies", {}).get(task)
        if isinstance(listed, dict) and listed.get("file") == path.name:
            validate_entry(task, listed, path.parent, _label(path.parent))
            entry = listed
    if entry is None:
        entry = manifest_entry(task, path)
    return Policy(task, path, entry, _session(path, threads))


_LOCK = threading.Lock()
_SETS: dict[str, tuple[tuple, PolicySet]] = {}


def clear_cache() -> None:
    with _LOCK:
        _SETS.clear()


__all__ = ["PolicySet", "Policy", "PolicyError", "open_policy", "TASK_GOALS", "validate_entry", "expected_layout",
           "expected_obs_dim", "clear_cache"]
