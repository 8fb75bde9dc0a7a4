"""ONNX export of trained actors and their entries in models/manifest.json.

The exported graph takes raw observations (normalisation baked in) and returns the
action mean in [-1, 1] units; the manifest records the observation layout and the
action mapping so the worker can refuse a policy that doesn't fit its code.
"""
from __future__ import annotations

import hashlib
import json
import time
from pathlib import Path

import numpy as np
import torch

from services import humanoid as H
from services import observations as O

MODELS_DIR = Path(__file__).resolve().parent.parent / "models"
MANIFEST = MODELS_DIR / "manifest.json"


class _Export(torch.nn.Module):
    def __init__(self, actor):
        super().__init__()
        self.actor = actor

    def forward(self, obs):
        return torch.clamp(self.actor(obs), -1.0, 1.0)


def export_actor(actor, obs_dim: int, path: Path, check_samples: int = 256) -> float:
    """Write the actor as ONNX and return the max abs difference to PyTorch."""
    import onnxruntime as ort

    actor = actor.eval()
    wrapper = _Export(actor)
    dummy = torch.zeros(1, obs_dim)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp.onnx")
    torch.onnx.export(wrapper, dummy, tmp, input_names=["obs"], output_names=["action"],
                      dynamic_axes={"obs": {0: "batch"}, "action": {0: "batch"}},
                      opset_version=17, dynamo=False)
    sess = ort.InferenceSession(str(tmp), providers=["CPUExecutionProvider"])
    x = (torch.randn(check_samples, obs_dim) * 3.0).float()
    with torch.no_grad():
        ref = wrapper(x).numpy()
    got = sess.run(None, {"obs": x.numpy()})[0]
    diff = float(np.abs(ref - got).max())
    if diff > 1e-4:
        raise RuntimeError(f"ONNX export of {path.name} differs from PyTorch by {diff:.2e}")
    tmp.replace(path)
    actor.train()
    return diff


def observation_layout(goal_name: str, goal_dim: int) -> list[dict]:
    return [{"name": "character_state", "dim": O.CHARACTER_STATE_DIM},
            {"name": goal_name, "dim": goal_dim}]


def register(task: str, path: Path, goal_name: str, goal_dim: int, info: dict) -> dict:
    """Add or replace the manifest entry for `task` in the manifest beside `path`."""
    manifest_path = path.parent / MANIFEST.name
    manifest = (json.loads(manifest_path.read_text()) if manifest_path.exists()
                else {"version": 1, "policies": {}})
    entry = {
        "file": path.name,
        "sha256": hashlib.sha256(path.read_bytes()).hexdigest(),
        "obs_dim": O.CHARACTER_STATE_DIM + goal_dim,
        "observation_layout": observation_layout(goal_name, goal_dim),
        "action_dim": H.NUM_DOF,
        "action_offset": [round(float(v), 6) for v in H.ACTION_OFFSET],
        "action_scale": [round(float(v), 6) for v in H.ACTION_SCALE],
        "joint_names": list(H.JOINT_NAMES),
        "control_dt": H.CONTROL_DT,
        "physics_dt": H.PHYSICS_DT,
        "exported_at": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        **info,
    }
    manifest["policies"][task] = entry
    manifest_path.write_text(json.dumps(manifest, indent=2) + "\n")
    return entry
